#pragma once
// The parts of history.h5, one per subsystem (docs/design/INTERFACE.md "Outputs"): each declares
// its series and fixed datasets and writes one row of each per sample. RunOutput holds them in
// the order their series appear in the file.
#include <memory>
#include <vector>

#include "brash/app/output/history_writer.h"
#include "brash/app/setup/simulation.h"
#include "brash/dem/state_archive.h"

namespace brash::app {

// What every section sees at a sample: the system's energies, computed once.
struct SampleState {
  const dem::EnergyReport& energy;
};

class HistorySection {
 public:
  virtual ~HistorySection() = default;
  virtual void declare(HistoryWriter& w) = 0;
  virtual void sample(HistoryWriter& w, const SampleState& s) = 0;
  // Checkpoints: what the section must remember across a restart.
  virtual void archive_state(dem::StateArchive&) {}
};

// The sections a run of `sim` writes; `monitor_ids`: output.monitor_particles.
std::vector<std::unique_ptr<HistorySection>> history_sections(Simulation& sim,
                                                              const std::vector<std::int64_t>& monitor_ids);

}  // namespace brash::app
