#pragma once
// Staggered coupling (docs/design/PHYSICS.md §3): the structure step is Δt_s = n·Δt_d. Over one structure step
// the DEM substeps see the surface move with the structure's last velocity; the structure then
// receives the nodal impulses of every substep divided by Δt_s, advances, and the surface takes its
// new position and velocity. First order in Δt_s; stable while Δt_s ≤ 0.5·2√(m_node/k_c).
#include "brash/coupling/structure_contacts.h"
#include "brash/coupling/structure_model.h"
#include "brash/coupling/structure_surface.h"
#include "brash/dem/dem_system.h"
#include "brash/fem/modal_solver.h"
#include "brash/fem/shell_model.h"

namespace brash::coupling {

class CoupledStepper {
 public:
  CoupledStepper(dem::DemSystem& dem, StructureSurface& surface, StructureContacts& contacts,
                 StructureModel& structure, int substeps);
  // One DEM step; every `substeps` DEM steps also one structure step.
  void step();
  int substeps() const { return substeps_; }
  std::int64_t structure_steps() const { return structure_steps_; }
  // The interval-average nodal loads of the last structure step.
  const Eigen::VectorXd& last_loads() const { return last_loads_; }
  // Wall-clock seconds spent so far: in the whole coupled step, in the structure's advance and the
  // surface's update, and in the particle–structure contacts (StructureContacts::add_forces). The
  // DEM's own share is the rest of the step.
  struct Timing {
    double step = 0.0, structure = 0.0, contacts = 0.0;
    double dem() const { return step - structure - contacts; }
    double coupling_fraction() const { return step > 0.0 ? (structure + contacts) / step : 0.0; }
  };
  Timing timing() const;
  // Checkpoints: the substep count, the loads, and the structure's state.
  void archive_state(dem::StateArchive& ar);

 private:
  dem::DemSystem& dem_;
  StructureSurface& surface_;
  StructureContacts& contacts_;
  StructureModel& structure_;
  int substeps_;
  int count_ = 0;
  bool surface_stale_ = true;  // the surface has not yet taken the structure's current state
  std::int64_t structure_steps_ = 0;
  Eigen::VectorXd last_loads_;
  double step_seconds_ = 0.0, structure_seconds_ = 0.0;
};

// The coupling limit √(m_node/k_c)·(√(1+ζ²) − ζ), ζ = γ·√(m_p/m_node) the contact dashpot on the node
// (docs/physics-choices.md §30; √(m_node/k_c) = 0.5·2√(m_node/k_c) undamped): m_node the smallest lumped nodal mass,
// k_c the normal contact stiffness at the overlap of an impact at `impact_speed` (largest over the
// particles).
// Per node, the mass a modal model (without static correction) shows to an impulse along its
// most compliant translation: 1/max_d Σ_i φ_i(n, d)² over the mass-normalized modes (+∞ at a node the
// modes do not move), for coupling_step_limit (docs/physics-choices.md §32).
// Structure steps per contact half period the modal model keeps (min_steps_per_contact below).
constexpr int kModalStepsPerContact = 8;
Eigen::VectorXd modal_nodal_mass(const fem::ShellModel& model, const fem::Modes& modes);

double coupling_step_limit(const Eigen::VectorXd& nodal_mass, const dem::ParticleStore& particles,
                           const dem::PairTable& pairs, const dem::ContactSettings& contact,
                           int structure_material, double impact_speed, int min_steps_per_contact = 0);

}  // namespace brash::coupling
