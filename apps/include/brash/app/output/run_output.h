#pragma once
// What `brash run` writes as it goes (docs/design/INTERFACE.md "Outputs"): history.h5 samples and
// the VTK series (particles, bonds, structure, structure contacts). On a restart it continues the
// files of the interrupted run, cut back to the checkpoint. A write that fails throws h5::Error or
// OutputError naming the file.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "brash/app/output/history_sections.h"
#include "brash/app/output/history_writer.h"
#include "brash/app/output/vtk_frames.h"
#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"
#include "brash/dem/state_archive.h"

namespace brash::app {

class RunOutput {
 public:
  // A new run: creates history.h5 and the VTK series. A restart (`restart` = the checkpoint's
  // archive): reopens them, cut back to the checkpoint.
  RunOutput(const Scene& scene, Simulation& sim, dem::StateArchive* restart = nullptr);

  // One history sample of the current state, whose energies are `energy`.
  void sample(const dem::EnergyReport& energy);
  // A VTK frame of the current state, when due at step `s` (and always at s = 0 for a new run).
  bool frame_due(std::int64_t s) const { return frames_ && frames_->due(s); }
  void write_frame() { frames_->write(); }
  void flush();
  void close(double wall_time) {
    history_.close(wall_time);
    flushed_time_ = last_sample_time_;
  }
  const std::filesystem::path& history_file() const { return history_.path(); }
  // The simulated time up to which history.h5 holds every sample on disk.
  double flushed_time() const { return flushed_time_; }
  // Checkpoints: rows of each history series, bond events written, VTK frames.
  void archive_state(dem::StateArchive& ar);

 private:
  const dem::DemSystem& sys_;
  HistoryWriter history_;
  std::vector<std::unique_ptr<HistorySection>> sections_;
  std::unique_ptr<VtkFrames> frames_;
  double last_sample_time_ = 0.0, flushed_time_ = 0.0;
};

}  // namespace brash::app
