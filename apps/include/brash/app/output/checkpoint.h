#pragma once
// Checkpoint files (docs/design/INTERFACE.md "Checkpoints", `brash run --restart`): the state every module lists
// through dem::StateArchive, kept in memory (snapshots of the last good state) and written to HDF5
// (a temporary name, then renamed, so a checkpoint on disk is always whole).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "brash/dem/state_archive.h"

namespace brash::app {

class MemoryArchive final : public dem::StateArchive {
 public:
  bool loading() const override { return loading_; }
  void set_loading(bool loading) { loading_ = loading; }
  void doubles(const std::string& name, std::vector<double>& values) override;
  void integers(const std::string& name, std::vector<std::int64_t>& values) override;
  void clear() { doubles_.clear(), integers_.clear(); }

  std::map<std::string, std::vector<double>> doubles_;
  std::map<std::string, std::vector<std::int64_t>> integers_;

 private:
  bool loading_ = false;
};

// How the run was started, so a restart rebuilds the same system.
struct RunIdentity {
  std::filesystem::path scene;         // absolute
  std::vector<std::string> overrides;  // --set, in order
  std::filesystem::path output_dir;    // absolute
  std::string resolved_scene;          // the scene with every default, to detect an edited scene
  bool force_dt = false;
  double time = 0.0;  // simulated time of the state
  std::int64_t step = 0;
  double wall_time = 0.0;  // s, the run's wall time up to the state, all parts (NaN: unknown)
};

// Writes `state` to `file` (through `file`.tmp and a rename). Throws InputError when it cannot.
void write_checkpoint(const std::filesystem::path& file, const RunIdentity& id, const MemoryArchive& state);
// Reads a checkpoint; the archive comes back in loading mode. Throws InputError naming the file.
MemoryArchive read_checkpoint(const std::filesystem::path& file, RunIdentity& id);
// The identity alone (not the state). Throws InputError naming the file.
RunIdentity read_checkpoint_identity(const std::filesystem::path& file);

}  // namespace brash::app
