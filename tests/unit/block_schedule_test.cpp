// BlockSchedule (block_schedule.h): contiguous ranges of fixed blocks, balanced by measured time.
// Identities: the ranges cover every block once, in order; each part's cost is within the largest
// block's cost of the even share (a boundary at the running sum nearest to k/parts of the total).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "brash/dem/block_schedule.h"

using namespace brash::dem;

namespace {

double part_sum(const std::vector<double>& cost, std::int64_t first, std::int64_t last) {
  return std::accumulate(cost.begin() + first, cost.begin() + last, 0.0);
}

}  // namespace

TEST(BlockSchedule, RangesCoverTheBlocksOnceAndBalanceWithinOneBlock) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + int(rng() % 60), parts = 1 + int(rng() % 4);
    std::vector<double> cost(static_cast<std::size_t>(n));
    for (double& c : cost) c = u(rng) * u(rng) * 10.0;  // skewed, as blocks at a pile-up are
    const std::vector<std::int64_t> s = balanced_starts(cost, parts);
    ASSERT_EQ(s.size(), std::size_t(parts) + 1);
    EXPECT_EQ(s.front(), 0);
    EXPECT_EQ(s.back(), n);
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    const double total = part_sum(cost, 0, n), largest = *std::max_element(cost.begin(), cost.end());
    for (int k = 0; k < parts; ++k)
      EXPECT_LE(std::abs(part_sum(cost, s[k], s[k + 1]) - total / parts), largest * (1.0 + 1e-12))
          << "trial " << trial << " part " << k;
  }
}

TEST(BlockSchedule, AHeavyBlockGetsAThreadOfItsOwn) {
  // 27 blocks as in the study scene, the first nine at a pile-up three times as costly.
  std::vector<double> cost(27, 1.0);
  for (int b = 0; b < 9; ++b) cost[std::size_t(b)] = 3.0;
  const std::vector<std::int64_t> s = balanced_starts(cost, 2);
  // Total 45: the first 7 blocks sum to 21 and the first 8 to 24, nearest to 22.5 is either; an
  // even split by count (14 | 13) would give 36 against 9.
  EXPECT_TRUE(s[1] == 7 || s[1] == 8) << s[1];
  const std::vector<double> heavy_first{10.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(balanced_starts(heavy_first, 2)[1], 1);
}

TEST(BlockSchedule, NoMeasurementMeansAnEvenSplit) {
  EXPECT_EQ(balanced_starts(std::vector<double>(10, 0.0), 2), (std::vector<std::int64_t>{0, 5, 10}));
  BlockSchedule s;
  s.plan(10, 2);  // first plan: no times yet
  EXPECT_EQ(s.starts(), (std::vector<std::int64_t>{0, 5, 10}));
  // Outside a parallel region the team has one thread, not the planned two: it gets every block.
  EXPECT_EQ(s.range(), (std::pair<std::int64_t, std::int64_t>{0, 10}));
}

TEST(BlockSchedule, RecordedTimesMoveTheBoundaryAndANewBlockCountResets) {
  BlockSchedule s;
  s.plan(4, 2);
  s.record(0, 3.0);  // block 0 as costly as the other three together
  for (int b = 1; b < 4; ++b) s.record(b, 1.0);
  s.plan(4, 2);  // the first measurement is taken as it is
  EXPECT_EQ(s.starts(), (std::vector<std::int64_t>{0, 1, 4}));
  s.plan(4, 2);  // a step without records keeps the costs
  EXPECT_EQ(s.starts(), (std::vector<std::int64_t>{0, 1, 4}));
  s.plan(6, 2);  // the list was rebuilt into another block count: even again
  EXPECT_EQ(s.starts(), (std::vector<std::int64_t>{0, 3, 6}));
}

TEST(BlockSchedule, StartAndFinishTimeBlocksOnlyWhenThereIsATeamToBalance) {
  auto busy = [] {  // about a millisecond of work the compiler keeps
    volatile double x = 0.0;
    for (int k = 0; k < 200000; ++k) x = x + 1e-9 * k;
  };
  BlockSchedule s;
  s.plan(4, 2);
  for (int b = 0; b < 2; ++b) {  // blocks 0 and 1 took about equal times, 2 and 3 none
    const double t = s.start();
    busy();
    s.finish(b, t);
  }
  s.plan(4, 2);
  EXPECT_EQ(s.starts(), (std::vector<std::int64_t>{0, 1, 4}));
  BlockSchedule one;
  one.plan(4, 1);
  EXPECT_EQ(one.start(), 0.0);  // no clock read for one thread
  one.finish(0, one.start());
  one.plan(4, 2);  // nothing was recorded: still the even split
  EXPECT_EQ(one.starts(), (std::vector<std::int64_t>{0, 2, 4}));
}
