#pragma once
// summary.json (docs/design/INTERFACE.md "Outputs"): the run's counts, time step, timings and the
// ice-load statistics of `brash stats`, written through nlohmann::json (strings escaped, NaN as
// null).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/scene/scene.h"
#include "brash/app/setup/calibration.h"
#include "brash/app/setup/simulation.h"

namespace brash::app {

using Json = nlohmann::ordered_json;

struct RunTimes {
  std::int64_t first_step = 0;  // the step this process started from (a restart's), else 0
  double wall = 0.0;            // s, this process
  double wall_total = 0.0;      // s, all parts of the run (NaN: an old checkpoint did not record it)
};

// The summary of a finished run; `loads`: the statistics of a coupled run; `calibration`: a
// calibration test's result.
Json run_summary(const Scene& scene, const Simulation& sim, const RunTimes& times,
                 const std::optional<RunLoadStatistics>& loads,
                 const std::optional<CalibrationResult>& calibration);

// The statistics of one direction and the force coefficient, as summary.json and `stats` give them.
Json load_statistics_json(const RunLoadStatistics& r);

// Writes `j` (indented) to `file`; throws OutputError naming the file when it cannot.
void write_json(const std::filesystem::path& file, const Json& j);

}  // namespace brash::app
