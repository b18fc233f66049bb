#pragma once
// The brash commands (docs/design/INTERFACE.md "Command line"). Each returns the process exit code; input errors
// and instabilities are thrown (InputError → 2, InstabilityError → 3) and mapped in main.cpp.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brash/app/analysis/statistics.h"

namespace brash::app {

struct CommonOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;               // --set KEY=VALUE
  int threads = -1;                                 // --threads; −1 = the scene's run.threads
  bool force_dt = false;                            // --force-dt
  std::optional<std::filesystem::path> output_dir;  // -o DIR
  std::optional<std::filesystem::path> restart;     // run --restart CHECKPOINT
  std::int64_t interrupt_at_step = -1;  // run --interrupt-at-step N (tests: as SIGINT after step N)
};

struct MeshCylinderOptions {
  double outer_diameter = 0.0, thickness = 0.0, height = 0.0, base_z = 0.0;
  int elements = 0;
  double waterline_band = 0.0, waterline_z = 0.0;
  std::filesystem::path output;
};

struct StatsOptions {
  std::filesystem::path history;
  double from = -1.0;               // < 0: output.spin_up of the run
  double to = -1.0;                 // < 0: the end of the run
  std::optional<double> threshold;  // --threshold: statistics.peak_threshold of the run otherwise
  bool json = false;                // --json: the summary.json block instead of the table
};

struct ViewOptions {
  std::filesystem::path run_dir;
  std::optional<std::filesystem::path> png;  // --png FILE: render a frame through pvpython
  std::optional<double> time;                // --time T: the frame's time (default: the last frame)
};

// What a finished run reports (for `study`).
struct RunReport {
  double wall_time = 0.0, simulated_time = 0.0, particle_steps_per_second = 0.0;  // this process's
  double wall_time_total = 0.0;  // all parts of a restarted run (NaN: an old checkpoint did not record it)
  std::int64_t steps = 0, particles = 0, bonds_broken = 0;
  bool has_loads = false;
  std::array<LoadStatistics, 3> loads{};  // x, y, z
  bool has_calibration = false;
  double calibration_modulus = 0.0, calibration_strength = 0.0;  // Pa
};

struct StudyOptions {
  CommonOptions common;           // scene, --set, --threads, --force-dt, -o
  std::vector<std::string> vary;  // KEY=V1,V2,...
  int seeds = 1;
  bool keep_vtk = false;
  bool resume = false;  // --resume: keep DIR/runs.csv's runs, continue checkpointed ones
};

int run_command(const CommonOptions& options, RunReport* report = nullptr);
int study_command(const StudyOptions& options);
int stats_command(const StatsOptions& options);
int mesh_cylinder_command(const MeshCylinderOptions& options);
int check_command(const CommonOptions& options);
int modal_command(const CommonOptions& options);
// Exit 5 when --png finds no pvpython (the state is written).
int view_command(const ViewOptions& options);

extern const char* const kVersion;

}  // namespace brash::app
