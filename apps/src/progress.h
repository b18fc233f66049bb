#pragma once
// Progress of a run on stderr: a bar redrawn in place on a terminal, a line every few seconds
// otherwise.
#include <chrono>
#include <cstdint>

namespace brash::app {

class Progress {
 public:
  Progress(double t_end, std::int64_t n_steps);
  void update(double t, std::int64_t step, bool force = false);
  void finish();

 private:
  double t_end_;
  std::int64_t n_steps_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace brash::app
