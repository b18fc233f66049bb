#pragma once
// What `brash run` writes as it goes (docs/design/INTERFACE.md "Outputs"): history.h5 samples and the VTK
// series (particles, bonds, structure, structure contacts). On a restart it continues the files of
// the interrupted run, cut back to the checkpoint.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brash/app/output/history_writer.h"
#include "brash/app/output/vtk_writer.h"
#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"
#include "brash/dem/state_archive.h"

namespace brash::app {

class RunOutput {
 public:
  // A new run: creates history.h5 and the VTK series. A restart (`restart` = the checkpoint's
  // archive): reopens them, cut back to the checkpoint.
  RunOutput(const Scene& scene, Simulation& sim, dem::StateArchive* restart = nullptr);

  // One history sample of the current state. Returns a description of what is not finite (NaN
  // position, velocity or energy) instead of writing, or nothing when the state is sound.
  std::optional<std::string> sample();
  // A VTK frame of the current state, when due at step `s` (and always at s = 0 for a new run).
  bool frame_due(std::int64_t s) const { return vtk_every_ > 0 && s % vtk_every_ == 0; }
  void write_frame();
  void flush() { history_->flush(); }
  void close(double wall_time) { history_->close(wall_time); }
  // Checkpoints: rows of each history series, bond events written, VTK frames.
  void archive_state(dem::StateArchive& ar);

 private:
  const Scene& scene_;
  Simulation& sim_;
  std::unique_ptr<HistoryWriter> history_;
  std::size_t events_written_ = 0;
  std::int64_t vtk_every_ = 0;
  std::filesystem::path vtk_dir_;
  std::unique_ptr<PvdSeries> pvd_particles_, pvd_bonds_, pvd_structure_, pvd_contacts_;
  int frame_ = 0;
  // For the runaway check: kinetic, rotational and elastic energy at the start, and the potential.
  double energy_in0_ = 0.0, potential0_ = 0.0;
};

}  // namespace brash::app
