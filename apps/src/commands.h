#pragma once
// The brash commands (INTERFACE.md "Command line"). Each returns the process exit code; input errors
// and instabilities are thrown (InputError → 2, InstabilityError → 3) and mapped in main.cpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace brash::app {

struct CommonOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  int threads = -1;                    // --threads; −1 = the scene's run.threads
  bool force_dt = false;               // --force-dt
  std::optional<std::filesystem::path> output_dir;  // -o DIR
  std::optional<std::filesystem::path> restart;     // run --restart CHECKPOINT
  std::int64_t interrupt_at_step = -1;              // run --interrupt-at-step N (tests: as SIGINT after step N)
};

struct MeshCylinderOptions {
  double outer_diameter = 0.0, thickness = 0.0, height = 0.0, base_z = 0.0;
  int elements = 0;
  double waterline_band = 0.0, waterline_z = 0.0;
  std::filesystem::path output;
};

struct StatsOptions {
  std::filesystem::path history;
  double from = -1.0;  // < 0: output.spin_up of the run
};

int run_command(const CommonOptions& options);
int stats_command(const StatsOptions& options);
int mesh_cylinder_command(const MeshCylinderOptions& options);
int check_command(const CommonOptions& options);
int modal_command(const CommonOptions& options);

extern const char* const kVersion;

}  // namespace brash::app
