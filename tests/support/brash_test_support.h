#pragma once
// Helpers for tests that run the `brash` program on a scene and read its history.h5 back through
// the HDF5 library.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace brash::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `brash ARGS` (the program built beside the tests) and captures its output.
CommandResult run_brash(const std::string& args);
// Runs a shell command and captures its output.
CommandResult run_command(const std::string& command);

// A fresh, empty directory under the build tree's test area.
std::filesystem::path fresh_dir(const std::string& name);

// Writes text to a file, returning its path.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text);

// A scene of one ice sphere (R = 0.05 m) dropped onto a floor from z = `start_z`, for tests of the
// program's behaviour rather than of its physics: `duration` s at dt = 1e-5 s, history samples
// every `history_interval` s with particle 0 monitored, VTK frames every `vtk_interval` s (0: none).
std::string sphere_on_floor_scene(double duration, double history_interval = 1e-3, double vtk_interval = 0.0,
                                  double start_z = 0.2);

// The repository's apps/scenes directory.
std::filesystem::path scenes_dir();
// The first number under `key` in DIR/summary.json, or NaN where the key is missing.
double summary_number(const std::filesystem::path& dir, const std::string& key);

struct Dataset {
  std::vector<double> values;
  std::vector<std::uint64_t> dims;
  std::string units;
};
Dataset read_dataset(const std::filesystem::path& file, const std::string& name);
// True for floating-point datasets (the series); false for string datasets such as monitor names.
bool is_float_dataset(const std::filesystem::path& file, const std::string& name);
bool has_dataset(const std::filesystem::path& file, const std::string& name);
std::vector<std::string> dataset_names(const std::filesystem::path& file);
// GoogleTest expectations that DIR_A/history.h5 and DIR_B/history.h5 hold the same datasets with the
// same bits in every float series (restarts, thread counts).
void expect_same_history(const std::filesystem::path& dir_a, const std::filesystem::path& dir_b);
double read_double_attribute(const std::filesystem::path& file, const std::string& name);

// The first non-finite value of a history file's float datasets: the dataset's name, or "" if all
// values are finite.
std::string first_non_finite(const std::filesystem::path& h5);

// dt_crit as `brash check` prints it (the number after "dt_crit"); NaN if the output has none.
double printed_dt_crit(const std::string& check_output);

// Time where a sampled signal crosses zero between samples k−1 and k (linear interpolation).
double crossing_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t k);

}  // namespace brash::test
