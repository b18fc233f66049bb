#pragma once
// DIR/runs.csv of `brash study` (one row per finished run): its fields, and reading it back so that
// `brash study --resume` keeps the runs a study already finished (docs/scenes.md, `study`).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace brash::app {

// A CSV field: quoted when it holds a comma or a quote (a quote doubled).
std::string csv_field(const std::string& s);
// The fields of one CSV line (quotes removed, doubled quotes undone).
std::vector<std::string> split_csv_line(const std::string& line);

struct FinishedRun {
  std::size_t setting = 0;          // index into the study's grid
  std::vector<std::string> values;  // the varied keys' values
  std::int64_t seed = 0;
  std::vector<double> quantities;  // in the file's column order
  std::string line;                // as read, to write back unchanged
};

struct FinishedRuns {
  std::vector<std::string> columns;  // the quantity columns (after setting, the keys and seed)
  std::vector<FinishedRun> runs;
};

// Reads `file` for a study varying `keys`: the header must be "setting,<keys...>,seed,<quantities>".
// Throws InputError naming the file and line where it is not.
FinishedRuns read_runs_csv(const std::filesystem::path& file, const std::vector<std::string>& keys);

}  // namespace brash::app
