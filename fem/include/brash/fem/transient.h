#pragma once
// Transient response of the linear shell (docs/design/PHYSICS.md §2): M ü + C u̇ + K u = f(t) on the free DOF.
//
//  - NewmarkIntegrator: HHT-α (Hilber, Hughes & Taylor 1977, α ∈ [−1/3, 0], γ = ½ − α,
//    β = (1 − α)²/4); α = 0 is Newmark's average acceleration. Factorizes its effective matrix once.
//  - CentralDifference: explicit, lumped (diagonal) mass; refuses a step above 2/ω_max.
//  - ModalSuperposition: N mass-normalized modes, each stepped by the exact update for a load linear
//    within the step (Nigam & Jennings 1969; Chopra, Dynamics of Structures, Table 5.2.1), modal
//    damping ζ_i, optional static correction for the truncated modes.
//  - Rayleigh damping C = aM + bK matched to ζ at two frequencies.
#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <memory>
#include <vector>

#include "brash/fem/modal_solver.h"

namespace brash::fem {

struct Rayleigh {
  double mass_factor = 0.0;       // a
  double stiffness_factor = 0.0;  // b
  // ζ(f) = a/(4πf) + b·πf
  double ratio_at(double frequency_hz) const;
};
// a and b such that ζ(f_a) = ζ(f_b) = zeta.
Rayleigh rayleigh_damping(double zeta, double f_a, double f_b);

class NewmarkIntegrator {
 public:
  NewmarkIntegrator(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                    Rayleigh damping, double dt, double hht_alpha = 0.0);
  // State at t0; the initial acceleration solves M a0 = f0 − C v0 − K u0.
  void initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0);
  void step(const Eigen::VectorXd& f_next);
  const Eigen::VectorXd& displacement() const { return u_; }
  const Eigen::VectorXd& velocity() const { return v_; }
  const Eigen::VectorXd& acceleration() const { return a_; }
  double dt() const { return dt_; }
  // The state that evolves (u, v, a, f), for checkpoints: read or overwrite in this order.
  std::vector<Eigen::VectorXd*> state() { return {&u_, &v_, &a_, &f_}; }

 private:
  const Eigen::SparseMatrix<double>& K_;
  const Eigen::SparseMatrix<double>& M_;
  Eigen::SparseMatrix<double> C_;
  double dt_, alpha_, beta_, gamma_;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> eff_;
  Eigen::VectorXd u_, v_, a_, f_;
  Eigen::VectorXd u_pred_, v_pred_, w_, z_, rhs_;  // per-step scratch (no allocation in step)
};

class CentralDifference {
 public:
  // M must be diagonal (lumped). Throws std::invalid_argument if dt > 2/ω_max.
  CentralDifference(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                    Rayleigh damping, double dt);
  void initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0);
  void step(const Eigen::VectorXd& f_next);
  const Eigen::VectorXd& displacement() const { return u_; }
  const Eigen::VectorXd& velocity() const { return v_; }
  const Eigen::VectorXd& acceleration() const { return a_; }
  double critical_step() const { return dt_crit_; }
  std::vector<Eigen::VectorXd*> state() { return {&u_, &v_, &a_}; }  // for checkpoints

 private:
  const Eigen::SparseMatrix<double>& K_;
  Eigen::SparseMatrix<double> C_;
  Eigen::VectorXd inv_m_;
  double dt_, dt_crit_ = 0.0;
  Eigen::VectorXd u_, v_, a_;
};

// ω_max² = λ_max(M⁻¹K) for a diagonal M, by power iteration (an upper estimate with a 1 % margin).
double max_frequency_squared(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& inv_m);

class ModalSuperposition {
 public:
  // `K` is needed only with static_correction (factorized once).
  ModalSuperposition(const Modes& modes, const Eigen::VectorXd& modal_damping, double dt,
                     const Eigen::SparseMatrix<double>* K_for_static_correction = nullptr);
  void initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::SparseMatrix<double>& M,
                  const Eigen::VectorXd& f0);
  void step(const Eigen::VectorXd& f_next);
  // One step under a load held constant over the step (the coupling's interval-average load).
  void step_constant(const Eigen::VectorXd& f);
  // Φq (+ the static correction of the truncated modes for the current load).
  Eigen::VectorXd displacement() const;
  Eigen::VectorXd velocity() const { return modes_.shapes * qd_; }
  const Eigen::VectorXd& modal_coordinates() const { return q_; }
  const Eigen::MatrixXd& shapes() const { return modes_.shapes; }
  const Eigen::VectorXd& modal_velocities() const { return qd_; }
  // ½Σ(q̇² + ω²q²), the kinetic + strain energy of the kept modes.
  double energy() const;
  std::vector<Eigen::VectorXd*> state() { return {&q_, &qd_, &p_, &f_}; }  // for checkpoints

 private:
  struct Coefficients {
    double A, B, C, D, Ap, Bp, Cp, Dp;
  };
  Modes modes_;
  std::vector<Coefficients> coef_;
  void advance_modal(const Eigen::VectorXd& p_next);     // q, q̇ over one step, modal load p_ → p_next
  Eigen::VectorXd modal_load(const Eigen::VectorXd& f);  // Φᵀf (over f's nonzero DOF when few)
  Eigen::VectorXd q_, qd_, p_;                           // modal coordinates, velocities, modal loads Φᵀf
  Eigen::VectorXd f_;                                    // current load (for the static correction)
  std::vector<Eigen::Index> nonzero_;                    // scratch of modal_load
  std::unique_ptr<Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>> kfac_;
};

}  // namespace brash::fem
