#pragma once
// Progress of a run on stderr: a bar redrawn in place on a terminal, a line every few seconds
// otherwise.
#include <chrono>
#include <cstdint>

namespace brash::app {

class Progress {
 public:
  // `first_step`: the step the run starts from in this process (a restart's), so that the rate and
  // the time left count the steps made here.
  Progress(double t_end, std::int64_t n_steps, std::int64_t first_step = 0);
  void update(double t, std::int64_t step, bool force = false);
  void finish();

 private:
  double t_end_;
  std::int64_t n_steps_, first_step_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace brash::app
