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

void balanced_starts(const std::vector<double>& cost, int parts, std::vector<std::int64_t>& starts) {
  const std::int64_t n = std::int64_t(cost.size());
  starts.assign(std::size_t(parts) + 1, n);
  double total = 0.0;
  for (double c : cost) total += c;
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (int k = 0; k < parts; ++k) starts[std::size_t(k)] = even_range(n, k, parts).first;
    return;
  }
  // sum = Σ cost[< b]; each boundary where |sum − k·total/parts| is least, at or after the last one
  // (on a tie the earlier: blocks that cost nothing go to the later part).
  starts[0] = 0;
  std::int64_t b = 0;
  double sum = 0.0;
  for (int k = 1; k < parts; ++k) {
    const double target = total * double(k) / double(parts);
    while (b < n && std::abs(sum + cost[std::size_t(b)] - target) < std::abs(sum - target))
      sum += cost[std::size_t(b++)];
    starts[std::size_t(k)] = b;
  }
}

std::vector<std::int64_t> balanced_starts(const std::vector<double>& cost, int parts) {
  std::vector<std::int64_t> starts;
  balanced_starts(cost, parts, starts);
  return starts;
}

void BlockSchedule::plan(std::int64_t blocks, int threads) {
  const std::size_t n = std::size_t(blocks);
  if (cost_.size() != n) {
    cost_.assign(n, 0.0);  // nothing measured: the split by count
  } else {
    double recorded = 0.0, known = 0.0;
    for (std::size_t b = 0; b < n; ++b) recorded += now_[b], known += cost_[b];
    if (recorded > 0.0 && std::isfinite(recorded)) {
      // The first measurement as it is, later ones smoothed into the cost.
      const double w = known > 0.0 ? kNewWeight : 1.0;
      for (std::size_t b = 0; b < n; ++b) cost_[b] = (1.0 - w) * cost_[b] + w * now_[b];
    }
  }
  now_.assign(n, 0.0);
  threads_ = threads < 1 ? 1 : threads;
  balanced_starts(cost_, threads_, start_);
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
