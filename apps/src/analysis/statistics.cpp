#include "brash/app/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace brash::app {

std::vector<double> peaks_between_upcrossings(const std::vector<double>& x, double level) {
  std::vector<double> peaks;
  bool started = false;
  double best = 0.0;
  for (std::size_t k = 1; k < x.size(); ++k) {
    const bool up = x[k - 1] < level && x[k] >= level;
    if (up) {
      if (started) peaks.push_back(best);
      started = true;
      best = x[k];
    } else if (started) {
      best = std::max(best, x[k]);
    }
  }
  return peaks;
}

LoadStatistics load_statistics(const std::vector<double>& t, const std::vector<double>& avg,
                               const std::vector<double>& mx, double from, double to) {
  LoadStatistics s;
  std::vector<double> window;
  double weighted = 0.0, duration = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double start = k == 0 ? 0.0 : t[k - 1];
    if (t[k] <= from || start >= to) continue;
    const double len = std::min(t[k], to) - std::max(start, from);
    const double full = t[k] - start;
    if (len <= 0.0 || full <= 0.0) continue;
    weighted += avg[k] * len;
    duration += len;
    window.push_back(avg[k]);
    if (std::abs(mx[k]) > std::abs(s.maximum)) s.maximum = mx[k];
  }
  s.n_samples = int(window.size());
  s.window = duration;
  if (duration <= 0.0) return s;
  s.mean = weighted / duration;
  std::vector<double> peaks = peaks_between_upcrossings(window, s.mean);
  s.n_peaks = int(peaks.size());
  if (!peaks.empty()) {
    std::sort(peaks.begin(), peaks.end(), std::greater<double>());
    const std::size_t third = std::max<std::size_t>(1, peaks.size() / 3);
    double sum = 0.0;
    for (std::size_t k = 0; k < third; ++k) sum += peaks[k];
    s.significant = sum / double(third);
  }
  return s;
}

}  // namespace brash::app
