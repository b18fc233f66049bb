#include "brash/coupling/structure_model.h"

#include <Eigen/Geometry>

namespace brash::coupling {
namespace {

class RigidStructure final : public StructureModel {
 public:
  explicit RigidStructure(int n_nodes) : zero_(Eigen::VectorXd::Zero(6 * n_nodes)) {}
  void advance(const Eigen::VectorXd&) override {}
  const Eigen::VectorXd& displacement() const override { return zero_; }
  const Eigen::VectorXd& velocity() const override { return zero_; }
  const Eigen::VectorXd& acceleration() const override { return zero_; }
  double energy() const override { return 0.0; }
  std::vector<Eigen::VectorXd*> state() override { return {}; }

 private:
  Eigen::VectorXd zero_;
};

class ModalStructure final : public StructureModel {
 public:
  ModalStructure(const fem::ShellModel& m, const fem::Modes& modes, const Eigen::VectorXd& zeta, double dt,
                 bool sc)
      : m_(m), ms_(modes, zeta, dt, sc ? &m.stiffness() : nullptr), dt_(dt), static_correction_(sc) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.n_free());
    ms_.initialize(zero, zero, m.mass(), zero);
    u_ = v_ = a_ = Eigen::VectorXd::Zero(m.n_dof());
    // The shapes on every DOF (zero rows on the supports): the fields come from one product each.
    phi_full_.resize(m.n_dof(), modes.shapes.cols());
    for (Eigen::Index k = 0; k < modes.shapes.cols(); ++k)
      phi_full_.col(k) = m.expand_to_full(modes.shapes.col(k));
  }
  void advance(const Eigen::VectorXd& loads) override {
    qd_old_ = ms_.modal_velocities();
    m_.restrict_to_free(loads, free_loads_);
    ms_.step_constant(free_loads_);
    // u = Φq (+ the static correction) and v = Φq̇ now (the surface needs them); the acceleration
    // Φ(q̇ − q̇_old)/Δt (the mean over the step) only when asked (output).
    if (static_correction_) {
      u_ = m_.expand_to_full(ms_.displacement());
    } else {
      u_.noalias() = phi_full_ * ms_.modal_coordinates();
    }
    v_.noalias() = phi_full_ * ms_.modal_velocities();
    a_current_ = false;
  }
  const Eigen::VectorXd& displacement() const override { return u_; }
  const Eigen::VectorXd& velocity() const override { return v_; }
  const Eigen::VectorXd& acceleration() const override {
    if (!a_current_) {
      a_.noalias() = phi_full_ * ((ms_.modal_velocities() - qd_old_) / dt_);
      a_current_ = true;
    }
    return a_;
  }
  double energy() const override { return ms_.energy(); }
  std::vector<Eigen::VectorXd*> state() override {
    std::vector<Eigen::VectorXd*> s = ms_.state();
    acceleration();  // current before it is saved or overwritten
    s.insert(s.end(), {&u_, &v_, &a_});
    return s;
  }

 private:
  const fem::ShellModel& m_;
  fem::ModalSuperposition ms_;
  double dt_;
  bool static_correction_;
  Eigen::MatrixXd phi_full_;  // Φ on all DOF
  Eigen::VectorXd u_, v_, qd_old_;
  Eigen::VectorXd free_loads_;  // the loads on the free DOF (kept: no allocation per step)
  mutable Eigen::VectorXd a_;
  mutable bool a_current_ = true;
};

class ShellStructure final : public StructureModel {
 public:
  ShellStructure(const fem::ShellModel& m, fem::Rayleigh d, double dt, Integrator kind, double alpha)
      : m_(m) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.n_free());
    if (kind == Integrator::central) {
      cd_ = std::make_unique<fem::CentralDifference>(m.stiffness(), m.mass(), d, dt);
      cd_->initialize(zero, zero, zero);
    } else {
      nm_ = std::make_unique<fem::NewmarkIntegrator>(m.stiffness(), m.mass(), d, dt,
                                                     kind == Integrator::hht ? alpha : 0.0);
      nm_->initialize(zero, zero, zero);
    }
    u_ = v_ = a_ = Eigen::VectorXd::Zero(m.n_dof());
  }
  void advance(const Eigen::VectorXd& loads) override {
    const Eigen::VectorXd f = m_.restrict_to_free(loads);
    if (nm_) {
      nm_->step(f);
      u_ = m_.expand_to_full(nm_->displacement());
      v_ = m_.expand_to_full(nm_->velocity());
      a_ = m_.expand_to_full(nm_->acceleration());
    } else {
      cd_->step(f);
      u_ = m_.expand_to_full(cd_->displacement());
      v_ = m_.expand_to_full(cd_->velocity());
      a_ = m_.expand_to_full(cd_->acceleration());
    }
  }
  const Eigen::VectorXd& displacement() const override { return u_; }
  const Eigen::VectorXd& velocity() const override { return v_; }
  const Eigen::VectorXd& acceleration() const override { return a_; }
  double energy() const override {
    const Eigen::VectorXd u = m_.restrict_to_free(u_), v = m_.restrict_to_free(v_);
    return 0.5 * v.dot(m_.mass() * v) + 0.5 * u.dot(m_.stiffness() * u);
  }
  std::vector<Eigen::VectorXd*> state() override {
    std::vector<Eigen::VectorXd*> s = nm_ ? nm_->state() : cd_->state();
    s.insert(s.end(), {&u_, &v_, &a_});
    return s;
  }

 private:
  const fem::ShellModel& m_;
  std::unique_ptr<fem::NewmarkIntegrator> nm_;
  std::unique_ptr<fem::CentralDifference> cd_;
  Eigen::VectorXd u_, v_, a_;
};

}  // namespace

std::unique_ptr<StructureModel> make_rigid_structure(int n_nodes) {
  return std::make_unique<RigidStructure>(n_nodes);
}

std::unique_ptr<StructureModel> make_modal_structure(const fem::ShellModel& model, const fem::Modes& modes,
                                                     const Eigen::VectorXd& zeta, double dt,
                                                     bool static_correction) {
  return std::make_unique<ModalStructure>(model, modes, zeta, dt, static_correction);
}

std::unique_ptr<StructureModel> make_shell_structure(const fem::ShellModel& model, fem::Rayleigh damping,
                                                     double dt, Integrator integrator, double hht_alpha) {
  return std::make_unique<ShellStructure>(model, damping, dt, integrator, hht_alpha);
}

std::array<double, 6> support_reaction(const fem::ShellModel& shell, const StructureModel& model,
                                       const Eigen::VectorXd& loads, const fem::Rayleigh& damping,
                                       const Eigen::Vector3d& origin) {
  const Eigen::VectorXd r =
      shell.support_reactions(model.displacement(), model.velocity(), model.acceleration(), loads,
                              damping.mass_factor, damping.stiffness_factor);
  Eigen::Vector3d rf = Eigen::Vector3d::Zero(), rm = Eigen::Vector3d::Zero();
  for (int node = 0; node < int(shell.mesh().nodes.size()); ++node) {
    const Eigen::Vector3d fn = r.segment<3>(6 * node), mn = r.segment<3>(6 * node + 3);
    rf += fn;
    rm += (shell.mesh().nodes[node] - origin).cross(fn) + mn;
  }
  return {rf[0], rf[1], rf[2], rm[0], rm[1], rm[2]};
}

}  // namespace brash::coupling
