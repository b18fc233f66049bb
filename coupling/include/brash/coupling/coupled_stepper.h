#pragma once
// Staggered coupling (PHYSICS.md §3): the structure step is Δt_s = n·Δt_d. Over one structure step
// the DEM substeps see the surface move with the structure's last velocity; the structure then
// receives the nodal impulses of every substep divided by Δt_s, advances, and the surface takes its
// new position and velocity. First order in Δt_s; stable while Δt_s ≤ 0.5·2√(m_node/k_c).
#include "brash/coupling/structure_contacts.h"
#include "brash/coupling/structure_model.h"
#include "brash/coupling/structure_surface.h"
#include "brash/dem/dem_system.h"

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
  // Checkpoints: the substep count, the loads, and the structure's state.
  void archive_state(dem::StateArchive& ar);

 private:
  dem::DemSystem& dem_;
  StructureSurface& surface_;
  StructureContacts& contacts_;
  StructureModel& structure_;
  int substeps_;
  int count_ = 0;
  std::int64_t structure_steps_ = 0;
  Eigen::VectorXd last_loads_;
};

// The coupling limit √(m_node/k_c)·(√(1+ζ²) − ζ), ζ = γ·√(m_p/m_node) the contact dashpot on the node
// (docs/physics-choices.md §30; √(m_node/k_c) = 0.5·2√(m_node/k_c) undamped): m_node the smallest lumped nodal mass,
// k_c the normal contact stiffness at the overlap of an impact at `impact_speed` (largest over the
// particles).
double coupling_step_limit(const Eigen::VectorXd& nodal_mass, const dem::ParticleStore& particles,
                           const dem::PairTable& pairs, const dem::ContactSettings& contact, int structure_material,
                           double impact_speed);

}  // namespace brash::coupling
