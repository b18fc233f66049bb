#include "brash/app/output/run_output.h"

#include <cmath>

#include "brash/app/cli/commands.h"

namespace brash::app {

namespace {

RootAttributes root_attributes(const Scene& scene, const Simulation& sim) {
  const dem::DemSystem& sys = *sim.system;
  const CoupledStructure* cs = sim.structure.get();
  RootAttributes attrs;
  attrs.version = kVersion;
  attrs.scene = scene.resolved_toml;
  attrs.dt = sim.dt;
  attrs.n_particles = std::int64_t(sys.particles().size());
  attrs.n_bonds = std::int64_t(sys.bonds().size());
  attrs.structure_diameter = cs ? 2.0 * cs->outer_radius : 0.0;
  attrs.spin_up = scene.output.spin_up;
  attrs.peak_threshold = scene.statistics.peak_threshold;
  if (!scene.ice.empty() && scene.ice.front().generated()) {
    const IceSpec& ice = scene.ice.front();
    attrs.ice_density = scene.materials[std::size_t(ice.material)].density;
    attrs.ice_thickness = ice.thickness;
    // The drive: a pusher's velocity, else the body's own, else the current.
    if (ice.pusher && !ice.pusher_follows_current) {
      attrs.drive_speed = ice.pusher->norm(), attrs.drive_basis = "pusher velocity";
    } else if (ice.velocity) {
      attrs.drive_speed = ice.velocity->norm(), attrs.drive_basis = "ice velocity";
    } else if (scene.water.present) {
      attrs.drive_speed = scene.water.settings.current.norm(), attrs.drive_basis = "current";
    }
  }
  return attrs;
}

}  // namespace

RunOutput::RunOutput(const Scene& scene, Simulation& sim, dem::StateArchive* restart) : sys_(*sim.system) {
  const dem::DemSystem& sys = *sim.system;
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
    history_.create(file, root_attributes(scene, sim));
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
