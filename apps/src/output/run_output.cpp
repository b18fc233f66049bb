#include "brash/app/output/run_output.h"

#include <cmath>

#include "brash/app/cli/commands.h"

namespace brash::app {

RunOutput::RunOutput(const Scene& scene, Simulation& sim, dem::StateArchive* restart) : sys_(*sim.system) {
  const dem::DemSystem& sys = *sim.system;
  const CoupledStructure* cs = sim.structure.get();
  sections_ = history_sections(sim, scene.output.monitor_particles);
  for (auto& s : sections_) s->declare(history_);
  const std::int64_t vtk_every =
      scene.output.vtk_interval > 0.0
          ? std::max<std::int64_t>(1, std::llround(scene.output.vtk_interval / sim.dt))
          : 0;
  frames_ = std::make_unique<VtkFrames>(sim, scene.output.dir / "vtk", vtk_every);
  const std::filesystem::path file = scene.output.dir / "history.h5";
  last_sample_time_ = flushed_time_ = sys.time();
  if (restart) {
    std::vector<std::int64_t> rows;
    restart->integers("output/history_rows", rows);
    history_.reopen(file, rows);
    archive_state(*restart);
  } else {
    history_.create(
        file, RootAttributes{kVersion, scene.resolved_toml, sim.dt, std::int64_t(sys.particles().size()),
                             std::int64_t(sys.bonds().size()), cs ? 2.0 * cs->outer_radius : 0.0});
  }
}

void RunOutput::archive_state(dem::StateArchive& ar) {
  if (!ar.loading()) {
    std::vector<std::int64_t> rows = history_.rows();
    ar.integers("output/history_rows", rows);
  }
  for (auto& s : sections_) s->archive_state(ar);
  frames_->archive_state(ar);
}

void RunOutput::sample(const dem::EnergyReport& energy) {
  const SampleState state{energy};
  for (auto& s : sections_) s->sample(history_, state);
  last_sample_time_ = sys_.time();
  history_.end_sample();
  if (!history_.buffered()) flushed_time_ = last_sample_time_;
}

void RunOutput::flush() {
  history_.flush();
  flushed_time_ = last_sample_time_;
}

}  // namespace brash::app
