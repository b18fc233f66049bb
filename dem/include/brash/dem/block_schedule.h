// Which thread computes which fixed blocks of a pass: contiguous ranges, balanced by each block's
// measured time in the previous steps.
//
// The fixed blocks, not the threads, set the order of every sum (force_passes.cpp), so the schedule
// changes speed only, never a result. An even split by block count left the threads of the study
// scene unequal: 27 blocks of 512 spheres give one thread 14 and the other 13 (the last one partial),
// and the ice piled at the pile has more contacts per sphere than the open field; the lighter thread
// waited at the barriers for about 8 % of the step (docs/performance.md, "Blocks balanced by time").
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace brash::dem {

class BlockSchedule {
 public:
  // Before the region: `blocks` fixed blocks shared by a team of `threads`. Takes in the times
  // recorded since the last plan (smoothed over steps); a new block count starts from an even split.
  void plan(std::int64_t blocks, int threads);
  // Inside the region: the calling thread's blocks [first, last). A team of another size than
  // planned (or none) gets an even split.
  std::pair<std::int64_t, std::int64_t> range() const;
  // Inside the region, around block b's work: `double t = s.start(); ...; s.finish(b, t);` records
  // the block's time. A plan for one thread has nothing to balance and reads no clock.
  double start() const { return threads_ > 1 ? clock() : 0.0; }
  void finish(std::int64_t b, double started) {
    if (threads_ > 1) record(b, clock() - started);
  }
  // The time of block b in this pass, in seconds (what finish() records).
  void record(std::int64_t b, double seconds) { now_[std::size_t(b)] += seconds; }
  // The planned first block of each thread, and the end (threads + 1 entries).
  const std::vector<std::int64_t>& starts() const { return start_; }

  // Seconds on a monotonic clock, for record().
  static double clock();

 private:
  std::vector<double> cost_;  // smoothed time per block; all zero until a step was measured
  std::vector<double> now_;   // recorded since the last plan
  std::vector<std::int64_t> start_;
  int threads_ = 1;
};

// The contiguous split of `cost` (one entry per block, not negative) into `parts` ranges of about
// equal sums: starts[k] is the first block of part k, starts[parts] = cost.size(). Each boundary is
// placed where the running sum comes nearest to k/parts of the total; no cost at all gives the
// split by count. The first form fills `starts` in place (no allocation per step).
void balanced_starts(const std::vector<double>& cost, int parts, std::vector<std::int64_t>& starts);
std::vector<std::int64_t> balanced_starts(const std::vector<double>& cost, int parts);

}  // namespace brash::dem
