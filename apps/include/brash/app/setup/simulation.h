#pragma once
// From a scene to a ready DEM system with its time step chosen (docs/design/PHYSICS.md §1.4).
#include <cstdint>
#include <memory>
#include <optional>

#include "brash/app/scene/scene.h"
#include "brash/app/setup/calibration.h"
#include "brash/app/setup/coupled_structure.h"
#include "brash/app/setup/ice_recycler.h"
#include "brash/dem/dem_system.h"

namespace brash::app {

struct Simulation {
  std::unique_ptr<dem::DemSystem> system;
  dem::TimeStepEstimate estimate;  // at start-up
  double impact_speed = 0.0;
  bool impact_speed_auto = true;
  double dt = 0.0;
  double dt_auto = 0.0;  // what "auto" gives: min(safety·dt_crit, t_c/20)
  double dt_own = 0.0;   // this build's dt for the scene (dt, unless a checkpoint's was adopted)
  bool force_dt = false;
  std::int64_t n_steps = 0;
  std::int64_t history_every = 1;               // steps per history sample
  std::unique_ptr<CoupledStructure> structure;  // null without [structure]
  // Generated ice: per body, what the generator made (counts, concentration) for `check` and the summary.
  struct BodyReport {
    IceKind kind = IceKind::spheres;
    std::int64_t spheres = 0, bonds = 0, floes = 0;
    double ice_fraction = 0.0, polygon_fraction = 0.0;
    double radius = 0.0, z_bottom = 0.0;
  };
  std::vector<BodyReport> bodies;
  std::vector<int> floe_body;  // floe number → [[ice]] body
  IdCounter ids;
  std::vector<IceRecycler> recyclers;
  std::int64_t recycle_every = 0;                 // steps between recycling passes
  std::unique_ptr<CalibrationProbe> calibration;  // [calibration] scenes
  // Cells crushed through against the structure and removed (docs/failure-laws.md "Crushed-through
  // cells"); the monitored particles (sorted) are never removed.
  std::int64_t extruded = 0;
  std::vector<dem::ParticleId> monitored;
  // One DEM step (and, every `substeps`, a structure step); crushed-through cells removed; recycling
  // every `recycle_every` steps; a calibration loader driven before it.
  void step();
  // Checkpoints: the DEM system, the structure and its contacts, ids, recyclers and the calibration
  // probe. Load into a Simulation prepared from the same scene.
  void archive_state(dem::StateArchive& ar);
};

// How far (relative) a checkpoint's dt may lie from this build's dt for the same scene and still be
// adopted on a restart. The scene's text is the same (the restart checks it), so a difference comes
// from the build: the estimate's 50 power iterations stop short of convergence, and another
// particle order moves them by about 1e-3 (5e-4 between builds f54ee2e and a83a269 on the 3-layer
// study scene). The run's periodic check against the current dt_crit still applies.
constexpr double kRestartDtTolerance = 0.01;

// Builds the particles and walls in scene order (ids 0, 1, … as docs/design/INTERFACE.md numbers them), picks the
// time step, refuses a dt above the critical step unless forced. Throws InputError. `checkpoint_dt`
// (a restart): the step the checkpointed run used; adopted in place of this build's when within
// kRestartDtTolerance of it, so that the step counts (duration, history interval, structure
// substeps) are those of that run.
Simulation prepare_simulation(const Scene& scene, bool force_dt_flag,
                              std::optional<double> checkpoint_dt = std::nullopt);

// 2 × the largest particle speed, at least 0.1 m/s (docs/design/INTERFACE.md, `run.impact_speed` default).
double default_impact_speed(double max_speed);

}  // namespace brash::app
