#include "brash/app/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace brash::app {

std::vector<double> excursion_peaks(const std::vector<double>& x, double level) {
  std::vector<double> peaks;
  bool above = false;
  for (double v : x) {
    if (v > level) {
      if (!above) peaks.push_back(v);
      peaks.back() = std::max(peaks.back(), v);
      above = true;
    } else {
      above = false;
    }
  }
  return peaks;
}

namespace {

// The intervals inside [from, to]: their averages and the length of each inside the window.
struct Window {
  std::vector<double> avg, len;
  double maximum = 0.0;
};

Window window_of(const std::vector<double>& t, const std::vector<double>& avg, const std::vector<double>& mx,
                 double from, double to) {
  Window w;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double start = k == 0 ? 0.0 : t[k - 1];
    if (t[k] <= from || start >= to) continue;
    const double len = std::min(t[k], to) - std::max(start, from);
    if (len <= 0.0 || t[k] - start <= 0.0) continue;
    w.avg.push_back(avg[k]);
    w.len.push_back(len);
    if (std::abs(mx[k]) > std::abs(w.maximum)) w.maximum = mx[k];
  }
  return w;
}

}  // namespace

LoadStatistics load_statistics(const std::vector<double>& t, const std::vector<double>& avg,
                               const std::vector<double>& mx, double from, double to,
                               double relative_threshold) {
  LoadStatistics s;
  s.relative_threshold = relative_threshold;
  const Window w = window_of(t, avg, mx, from, to);
  s.n_samples = int(w.avg.size());
  s.maximum = w.maximum;
  if (w.avg.empty()) return s;
  double weighted = 0.0, duration = 0.0;
  for (std::size_t k = 0; k < w.avg.size(); ++k) {
    weighted += w.avg[k] * w.len[k];
    duration += w.len[k];
  }
  s.window = duration;
  s.time_mean = weighted / duration;
  const double largest = *std::max_element(w.avg.begin(), w.avg.end());
  if (!(largest > 0.0)) return s;  // never loaded in this direction: no peaks
  s.threshold = relative_threshold * largest;
  double loaded = 0.0;
  for (std::size_t k = 0; k < w.avg.size(); ++k)
    if (w.avg[k] > s.threshold) loaded += w.len[k];
  s.loaded_fraction = loaded / duration;
  std::vector<double> peaks = excursion_peaks(w.avg, s.threshold);
  s.n_peaks = int(peaks.size());
  double sum = 0.0;
  for (double p : peaks) sum += p;
  s.mean = sum / double(peaks.size());  // at least one: the largest average is above u
  std::sort(peaks.begin(), peaks.end(), std::greater<double>());
  const std::size_t third = std::max<std::size_t>(1, peaks.size() / 3);
  sum = 0.0;
  for (std::size_t k = 0; k < third; ++k) sum += peaks[k];
  s.significant = sum / double(third);
  return s;
}

}  // namespace brash::app
