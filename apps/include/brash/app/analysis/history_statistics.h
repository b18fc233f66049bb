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
  double from = 0.0;                        // start of the analysis window, s
  double to = 0.0;                          // its end, s (infinity: the end of the run)
  double history_interval = 0.0;            // s (first interval)
  std::array<LoadStatistics, 3> direction;  // x, y, z
  // Ice force coefficient C = F/(ρ_i·v²·D·h) (docs/design/PHYSICS.md §4): the scale ρ_i·v²·D·h in N from the stored
  // scene (first [[ice]] body: its material's density and thickness; v its pusher's or own velocity,
  // else the current; D the cylinder's outer diameter), 0 where the scene does not give all four.
  double coefficient_scale = 0.0;
  std::string coefficient_basis;  // how the scale was made, for the reader
};

// `from` defaults to output.spin_up of the resolved scene stored in the file, `to` to the end of the
// run. Throws InputError.
RunLoadStatistics history_load_statistics(const std::filesystem::path& history, std::optional<double> from,
                                          std::optional<double> to = std::nullopt);

}  // namespace brash::app
