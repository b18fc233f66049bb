#pragma once
// Ice-load statistics of a stored run, read from its history.h5: what `brash stats` prints and what
// `brash run` puts in summary.json (the same function, so the two always agree).
#include <array>
#include <filesystem>
#include <optional>

#include "statistics.h"

namespace brash::app {

struct RunLoadStatistics {
  double from = 0.0;              // start of the analysis window, s
  double history_interval = 0.0;  // s (first interval)
  std::array<LoadStatistics, 3> direction;  // x, y, z
};

// `from` defaults to output.spin_up of the resolved scene stored in the file. Throws InputError.
RunLoadStatistics history_load_statistics(const std::filesystem::path& history, std::optional<double> from);

}  // namespace brash::app
