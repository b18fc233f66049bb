// Contiguous block ranges balanced by measured time (see block_schedule.h).
#include "brash/dem/block_schedule.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <chrono>
#include <cmath>

namespace brash::dem {
namespace {

// Weight of the newest step's times in the smoothed cost: a pile-up changes over thousands of
// steps, one step's time is disturbed by interrupts and by the other thread's memory traffic.
constexpr double kNewWeight = 0.25;

std::pair<std::int64_t, std::int64_t> even_range(std::int64_t blocks, int part, int parts) {
  return {blocks * part / parts, blocks * (part + 1) / parts};
}

}  // namespace

std::vector<std::int64_t> balanced_starts(const std::vector<double>& cost, int parts) {
  const std::int64_t n = std::int64_t(cost.size());
  std::vector<std::int64_t> starts(std::size_t(parts) + 1, n);
  starts[0] = 0;
  double total = 0.0;
  for (double c : cost) total += c;
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (int k = 0; k < parts; ++k) starts[std::size_t(k)] = even_range(n, k, parts).first;
    return starts;
  }
  // sum = Σ cost[< b]; each boundary where |sum − k·total/parts| is least, at or after the last one
  // (on a tie the earlier: blocks that cost nothing go to the later part).
  std::int64_t b = 0;
  double sum = 0.0;
  for (int k = 1; k < parts; ++k) {
    const double target = total * double(k) / double(parts);
    while (b < n && std::abs(sum + cost[std::size_t(b)] - target) < std::abs(sum - target)) sum += cost[std::size_t(b++)];
    starts[std::size_t(k)] = b;
  }
  return starts;
}

void BlockSchedule::plan(std::int64_t blocks, int threads) {
  const std::size_t n = std::size_t(blocks);
  if (cost_.size() != n) {
    cost_.assign(n, 1.0);
    measured_ = false;
  } else {
    double recorded = 0.0;
    for (double t : now_) recorded += t;
    if (recorded > 0.0 && std::isfinite(recorded)) {
      for (std::size_t b = 0; b < n; ++b)
        cost_[b] = measured_ ? (1.0 - kNewWeight) * cost_[b] + kNewWeight * now_[b] : now_[b];
      measured_ = true;
    }
  }
  now_.assign(n, 0.0);
  threads_ = threads < 1 ? 1 : threads;
  start_ = balanced_starts(cost_, threads_);
}

std::pair<std::int64_t, std::int64_t> BlockSchedule::range() const {
  int tid = 0, team = 1;
#ifdef _OPENMP
  tid = omp_get_thread_num();
  team = omp_get_num_threads();
#endif
  if (team != threads_) return even_range(std::int64_t(cost_.size()), tid, team);
  return {start_[std::size_t(tid)], start_[std::size_t(tid) + 1]};
}

double BlockSchedule::clock() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace brash::dem
