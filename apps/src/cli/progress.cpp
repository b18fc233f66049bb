#include "brash/app/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace brash::app {

Progress::Progress(double t_end, std::int64_t n_steps, std::int64_t first_step)
    : t_end_(t_end),
      n_steps_(n_steps),
      first_step_(first_step),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(double t, std::int64_t step, bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force && since < (tty_ ? 0.25 : 5.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = n_steps_ > 0 ? double(step) / double(n_steps_) : 1.0;
  const double rate = elapsed > 0.0 ? double(step - first_step_) / elapsed : 0.0;
  const double left = rate > 0.0 ? double(n_steps_ - step) / rate : 0.0;
  if (tty_) {
    char bar[31];
    const int filled = int(frac * 30.0);
    for (int k = 0; k < 30; ++k) bar[k] = k < filled ? '#' : '.';
    bar[30] = '\0';
    std::fprintf(stderr, "\r[%s] t = %.4g / %.4g s  %.3g steps/s  %.0f s left   ", bar, t, t_end_, rate,
                 left);
  } else {
    std::fprintf(stderr, "progress: t = %.6g / %.6g s (%.1f %%), %.3g steps/s, %.0f s left\n", t, t_end_,
                 100.0 * frac, rate, left);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace brash::app
