#pragma once
// Ice-load statistics (docs/design/PHYSICS.md §4) on stored series, over the analysis window (after
// spin-up). A peak is the largest interval average of one excursion above the threshold
// u = relative threshold × the window's largest interval average (from an up-crossing of u to the
// next down-crossing; an excursion cut by an end of the window counts with its part inside).
//   mean        = mean of the peaks (the seed paper's "mean ice load", the mean wave height H̄)
//   significant = mean of the highest third of the peaks (H₁/₃; at least the highest one)
//   maximum     = the largest interval maximum (independent of the history interval)
//   time_mean   = mean of the interval averages weighted by their length (impulse per time)
// beside the number of peaks, the loaded fraction (the part of the window above u) and u.
#include <limits>
#include <vector>

namespace brash::app {

// statistics.peak_threshold's default: contact chatter below 5 % of the largest load is no event.
inline constexpr double kDefaultPeakThreshold = 0.05;

struct LoadStatistics {
  double mean = 0.0;         // mean of the peaks, N (0 without peaks)
  double significant = 0.0;  // mean of the highest third of the peaks, N
  double maximum = 0.0;      // signed: the interval maximum of largest magnitude
  double time_mean = 0.0;    // time-weighted mean of the interval averages, N
  int n_peaks = 0;
  double loaded_fraction = 0.0;     // part of the window's time with the interval average above u
  double threshold = 0.0;           // u, N
  double relative_threshold = 0.0;  // u / the window's largest interval average
  int n_samples = 0;
  double window = 0.0;  // s
};

// t: end times of the intervals; avg: interval averages; max: interval maxima (signed, largest
// magnitude). The window is [from, to]: intervals overlapping it are used, an interval straddling
// an end counting only its part inside the window. 0 < relative_threshold < 1.
LoadStatistics load_statistics(const std::vector<double>& t, const std::vector<double>& avg,
                               const std::vector<double>& max, double from,
                               double to = std::numeric_limits<double>::infinity(),
                               double relative_threshold = kDefaultPeakThreshold);

// The largest value of each run of consecutive values above `level`, in order.
std::vector<double> excursion_peaks(const std::vector<double>& x, double level);

}  // namespace brash::app
