#pragma once
// The structure models behind one interface (docs/design/ARCHITECTURE.md "Extension points"): `rigid` (no FEM,
// loads only), `modal` (N modes, exact update for loads held within a step, optional static
// correction), `shell` (the full mesh: Newmark, HHT-α or central differences). The coupled stepper
// applies the interval-average nodal loads, advances one structure step and reads the motion back.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "brash/coupling/integrator.h"
#include "brash/fem/modal_solver.h"
#include "brash/fem/shell_model.h"
#include "brash/fem/transient.h"

namespace brash::coupling {

class StructureModel {
 public:
  virtual ~StructureModel() = default;
  // One structure step of dt under `loads` (6 per node, all nodes) held over the step.
  virtual void advance(const Eigen::VectorXd& loads) = 0;
  // Node displacements, velocities and accelerations, 6 per node (zero at held DOF).
  virtual const Eigen::VectorXd& displacement() const = 0;
  virtual const Eigen::VectorXd& velocity() const = 0;
  virtual const Eigen::VectorXd& acceleration() const = 0;
  // Kinetic + strain energy, J.
  virtual double energy() const = 0;
  // The evolving state (the model's own and its integrator's), for checkpoints.
  virtual std::vector<Eigen::VectorXd*> state() = 0;
};

std::unique_ptr<StructureModel> make_rigid_structure(int n_nodes);
std::unique_ptr<StructureModel> make_modal_structure(const fem::ShellModel& model, const fem::Modes& modes,
                                                     const Eigen::VectorXd& damping_ratio, double dt,
                                                     bool static_correction);
std::unique_ptr<StructureModel> make_shell_structure(const fem::ShellModel& model, fem::Rayleigh damping,
                                                     double dt, Integrator integrator, double hht_alpha);

// Force and moment the supports (clamps, springs) exert on the structure, about `origin`: the sum
// of fem::ShellModel::support_reactions over the nodes, from the model's motion and the loads of
// its last step (6 per node). {F_x, F_y, F_z, M_x, M_y, M_z}, N and N·m.
std::array<double, 6> support_reaction(const fem::ShellModel& shell, const StructureModel& model,
                                       const Eigen::VectorXd& loads, const fem::Rayleigh& damping,
                                       const Eigen::Vector3d& origin);

}  // namespace brash::coupling
