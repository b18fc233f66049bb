#pragma once
// Ice-load statistics (docs/design/PHYSICS.md §4) on stored series: over the analysis window (after spin-up),
// the mean of the interval averages (weighted by interval length, so independent of the interval),
// the maximum from the interval maxima (independent of the interval), and the significant load:
// the mean of the highest third of the peaks of the interval-average series, a peak being the
// largest value between two successive up-crossings of the mean.
#include <limits>
#include <vector>

namespace brash::app {

struct LoadStatistics {
  double mean = 0.0;
  double maximum = 0.0;  // signed: the value of largest magnitude
  double significant = 0.0;
  int n_peaks = 0;
  int n_samples = 0;
  double window = 0.0;  // s
};

// t: end times of the intervals; avg: interval averages; max: interval maxima (signed, largest
// magnitude). The window is [from, to]: intervals overlapping it are used, an interval straddling
// an end counting only its part inside the window.
LoadStatistics load_statistics(const std::vector<double>& t, const std::vector<double>& avg,
                               const std::vector<double>& max, double from,
                               double to = std::numeric_limits<double>::infinity());

// Peaks between successive up-crossings of `level` (the values only).
std::vector<double> peaks_between_upcrossings(const std::vector<double>& x, double level);

}  // namespace brash::app
