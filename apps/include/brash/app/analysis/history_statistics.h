#pragma once
// Ice-load statistics of a stored run, read from its history.h5: what `brash stats` prints and what
// `brash run` puts in summary.json (the same function, so the two always agree).
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "brash/app/analysis/statistics.h"

namespace brash::app {

struct RunLoadStatistics {
  double from = 0.0;                              // start of the analysis window, s
  double to = 0.0;                                // its end, s (infinity: the end of the run)
  double history_interval = 0.0;                  // s (first interval)
  double peak_threshold = kDefaultPeakThreshold;  // relative: statistics.peak_threshold or --threshold
  std::array<LoadStatistics, 3> direction;        // x, y, z
  // Ice force coefficient C = F/(ρ_i·v²·D·h) (docs/design/PHYSICS.md §4): the scale ρ_i·v²·D·h in N
  // from the history's typed root attributes (ice_density, ice_thickness and drive_speed of the
  // first [[ice]] body: its pusher's or own velocity, else the current; structure_outer_diameter),
  // 0 where the run does not give all four.
  double coefficient_scale = 0.0;
  std::string coefficient_basis;  // how the scale was made, for the reader
};

// `from` defaults to the history's spin_up attribute (output.spin_up), `to` to the end of the
// run, `threshold` to its peak_threshold attribute (statistics.peak_threshold; 0.05 in histories
// written before it existed). Throws InputError, also for a threshold outside (0, 1).
RunLoadStatistics history_load_statistics(const std::filesystem::path& history, std::optional<double> from,
                                          std::optional<double> to = std::nullopt,
                                          std::optional<double> threshold = std::nullopt);

}  // namespace brash::app
