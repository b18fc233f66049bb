#pragma once
// The VTK series of a run (docs/design/INTERFACE.md "Outputs", vtk/): particles, bonds, the rigid floes'
// centres and body frames, the structure and its contacts, one frame every output.vtk_interval. A failed write throws
// OutputError naming the file.
#include <cstdint>
#include <filesystem>
#include <memory>

#include "brash/app/output/vtk_writer.h"
#include "brash/app/setup/simulation.h"
#include "brash/dem/state_archive.h"

namespace brash::app {

class VtkFrames {
 public:
  // `every`: DEM steps between frames (0: no VTK output; nothing is created).
  VtkFrames(Simulation& sim, const std::filesystem::path& dir, std::int64_t every);
  bool due(std::int64_t step) const { return every_ > 0 && step % every_ == 0; }
  void write();
  // Checkpoints: the frames written and their times.
  void archive_state(dem::StateArchive& ar);

 private:
  void write_particles(const char* name);
  void write_bonds(const char* name);
  void write_bodies(const char* name);
  void write_structure(const char* name);
  void write_contacts(const char* name);
  Simulation& sim_;
  std::filesystem::path dir_;
  std::int64_t every_ = 0;
  std::unique_ptr<PvdSeries> particles_, bonds_, bodies_, structure_, contacts_;
  int frame_ = 0;
  std::vector<double> xyz_;  // particle centres of the frame (shared by particles and bonds)
};

}  // namespace brash::app
