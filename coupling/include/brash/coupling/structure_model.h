#pragma once
// The structure models behind one interface (docs/design/ARCHITECTURE.md "Extension points"): `rigid` (no FEM,
// loads only), `modal` (N modes, exact update for loads held within a step, optional static
// correction), `shell` (the full mesh: Newmark, HHT-α or central differences). The coupled stepper
// applies the interval-average nodal loads, advances one structure step and reads the motion back.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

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
enum class Integrator { newmark, hht, central };
std::unique_ptr<StructureModel> make_shell_structure(const fem::ShellModel& model, fem::Rayleigh damping,
                                                     double dt, Integrator integrator, double hht_alpha);

}  // namespace brash::coupling
