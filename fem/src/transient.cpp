#include "brash/fem/transient.h"

#include <cmath>
#include <stdexcept>

namespace brash::fem {

double Rayleigh::ratio_at(double f) const {
  const double w = 2.0 * M_PI * f;
  return 0.5 * (mass_factor / w + stiffness_factor * w);
}

Rayleigh rayleigh_damping(double zeta, double f_a, double f_b) {
  const double wa = 2.0 * M_PI * f_a, wb = 2.0 * M_PI * f_b;
  Rayleigh r;
  if (zeta == 0.0) return r;
  if (std::abs(wa - wb) < 1e-12 * wa) {  // one frequency: mass and stiffness parts share ζ equally
    r.mass_factor = zeta * wa;
    r.stiffness_factor = zeta / wa;
    return r;
  }
  r.mass_factor = 2.0 * zeta * wa * wb / (wa + wb);
  r.stiffness_factor = 2.0 * zeta / (wa + wb);
  return r;
}

NewmarkIntegrator::NewmarkIntegrator(const Eigen::SparseMatrix<double>& K,
                                     const Eigen::SparseMatrix<double>& M, Rayleigh d, double dt,
                                     double hht_alpha)
    : K_(K), M_(M), dt_(dt), alpha_(hht_alpha) {
  if (!(hht_alpha <= 0.0 && hht_alpha >= -1.0 / 3.0))
    throw std::invalid_argument("HHT-α must lie in [−1/3, 0]");
  if (!(dt > 0.0)) throw std::invalid_argument("time step must be positive");
  gamma_ = 0.5 - alpha_;
  beta_ = 0.25 * (1.0 - alpha_) * (1.0 - alpha_);
  C_ = d.mass_factor * M + d.stiffness_factor * K;
  const Eigen::SparseMatrix<double> eff =
      M + ((1.0 + alpha_) * gamma_ * dt) * C_ + ((1.0 + alpha_) * beta_ * dt * dt) * K;
  eff_.setMode(Eigen::CholmodSimplicialLLt);  // repeated solves: no BLAS-2 calls on small supernodes
  eff_.compute(eff);
  if (eff_.info() != Eigen::Success)
    throw std::runtime_error("Newmark: the effective matrix is not positive definite");
}

void NewmarkIntegrator::initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                   const Eigen::VectorXd& f0) {
  u_ = u0;
  v_ = v0;
  f_ = f0;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> mfac(M_);
  if (mfac.info() != Eigen::Success)
    throw std::runtime_error("Newmark: the mass matrix is not positive definite");
  a_ = mfac.solve(f0 - C_ * v0 - K_ * u0);
}

void NewmarkIntegrator::step(const Eigen::VectorXd& f_next) {
  // M a₁ + (1+α)(C v₁ + K u₁) − α(C v₀ + K u₀) = (1+α) f₁ − α f₀ with the Newmark updates
  // u₁ = ũ + βΔt² a₁, v₁ = ṽ + γΔt a₁ (predictors ũ, ṽ from the old state).
  const double dt = dt_;
  u_pred_ = u_ + dt * v_ + ((0.5 - beta_) * dt * dt) * a_;
  v_pred_ = v_ + ((1.0 - gamma_) * dt) * a_;
  // (1+α)(C ṽ + K ũ) − α(C v₀ + K u₀) = C w + K z: two sparse products instead of four.
  w_ = (1.0 + alpha_) * v_pred_ - alpha_ * v_;
  z_ = (1.0 + alpha_) * u_pred_ - alpha_ * u_;
  rhs_ = (1.0 + alpha_) * f_next - alpha_ * f_ - (C_ * w_ + K_ * z_);
  a_ = eff_.solve(rhs_);
  u_ = u_pred_ + (beta_ * dt * dt) * a_;
  v_ = v_pred_ + (gamma_ * dt) * a_;
  f_ = f_next;
}

double max_frequency_squared(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& inv_m) {
  const Eigen::VectorXd s = inv_m.cwiseSqrt();
  Eigen::VectorXd x = Eigen::VectorXd::Ones(K.rows()) + 0.1 * Eigen::VectorXd::LinSpaced(K.rows(), 0.0, 1.0);
  x.normalize();
  double lambda = 0.0;
  for (int it = 0; it < 300; ++it) {
    Eigen::VectorXd y = s.asDiagonal() * (K * (s.asDiagonal() * x));
    const double l = x.dot(y);
    const double ny = y.norm();
    if (ny == 0.0) break;
    x = y / ny;
    if (std::abs(l - lambda) < 1e-10 * std::abs(l)) {
      lambda = l;
      break;
    }
    lambda = l;
  }
  // Gershgorin bound as a safe cap on a slowly converging estimate.
  double gersh = 0.0;
  for (int c = 0; c < K.outerSize(); ++c) {
    double row = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      row += std::abs(it.value()) * s(it.row()) * s(c);
    gersh = std::max(gersh, row);
  }
  return std::min(1.01 * lambda, gersh);
}

CentralDifference::CentralDifference(const Eigen::SparseMatrix<double>& K,
                                     const Eigen::SparseMatrix<double>& M, Rayleigh d, double dt)
    : K_(K), dt_(dt) {
  inv_m_.resize(M.rows());
  for (int k = 0; k < M.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, k); it; ++it)
      if (it.row() != it.col() && it.value() != 0.0)
        throw std::invalid_argument("central differences need a lumped (diagonal) mass matrix");
  const Eigen::VectorXd diag = M.diagonal();
  for (int k = 0; k < diag.size(); ++k) {
    if (!(diag(k) > 0.0)) throw std::invalid_argument("central differences: a DOF has no mass");
    inv_m_(k) = 1.0 / diag(k);
  }
  C_ = d.mass_factor * M + d.stiffness_factor * K;
  const double w2 = max_frequency_squared(K, inv_m_);
  dt_crit_ = 2.0 / std::sqrt(w2);
  if (dt > dt_crit_) {
    throw std::invalid_argument("central differences: dt = " + std::to_string(dt) +
                                " s exceeds the critical step " + std::to_string(dt_crit_) + " s = 2/ω_max");
  }
}

void CentralDifference::initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                   const Eigen::VectorXd& f0) {
  u_ = u0;
  v_ = v0;
  a_ = inv_m_.asDiagonal() * (f0 - C_ * v0 - K_ * u0);
}

void CentralDifference::step(const Eigen::VectorXd& f_next) {
  // Kick–drift–kick (the velocity form of central differences); damping from the half-step velocity.
  const Eigen::VectorXd v_half = v_ + (0.5 * dt_) * a_;
  u_ += dt_ * v_half;
  a_ = inv_m_.asDiagonal() * (f_next - K_ * u_ - C_ * v_half);
  v_ = v_half + (0.5 * dt_) * a_;
}

ModalSuperposition::ModalSuperposition(const Modes& modes, const Eigen::VectorXd& zeta, double dt,
                                       const Eigen::SparseMatrix<double>* K)
    : modes_(modes) {
  const int n = int(modes.omega2.size());
  if (zeta.size() != n) throw std::invalid_argument("modal superposition: one damping ratio per mode");
  coef_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double w = std::sqrt(std::max(modes.omega2(i), 0.0)), z = zeta(i);
    if (!(w > 0.0) || !(z >= 0.0 && z < 1.0))
      throw std::invalid_argument("modal superposition: need ω > 0, 0 ≤ ζ < 1");
    const double k = w * w, r = std::sqrt(1.0 - z * z), wd = w * r;
    const double e = std::exp(-z * w * dt), s = std::sin(wd * dt), c = std::cos(wd * dt);
    Coefficients q;
    q.A = e * (z / r * s + c);
    q.B = e * s / wd;
    q.C = (2.0 * z / (w * dt) +
           e * (((1.0 - 2.0 * z * z) / (wd * dt) - z / r) * s - (1.0 + 2.0 * z / (w * dt)) * c)) /
          k;
    q.D = (1.0 - 2.0 * z / (w * dt) + e * ((2.0 * z * z - 1.0) / (wd * dt) * s + 2.0 * z / (w * dt) * c)) / k;
    q.Ap = -e * (w / r * s);
    q.Bp = e * (c - z / r * s);
    q.Cp = (-1.0 / dt + e * ((w / r + z / (dt * r)) * s + c / dt)) / k;
    q.Dp = (1.0 - e * (z / r * s + c)) / (k * dt);
    coef_[i] = q;
  }
  if (K) {
    kfac_ = std::make_unique<Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>>();
    kfac_->setMode(Eigen::CholmodSimplicialLLt);  // a solve every step: see NewmarkIntegrator
    kfac_->compute(*K);
    if (kfac_->info() != Eigen::Success)
      throw std::runtime_error("modal superposition: K is not positive definite");
  }
}

void ModalSuperposition::initialize(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                    const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& f0) {
  q_ = modes_.shapes.transpose() * (M * u0);
  qd_ = modes_.shapes.transpose() * (M * v0);
  p_ = modes_.shapes.transpose() * f0;
  f_ = f0;
}

Eigen::VectorXd ModalSuperposition::modal_load(const Eigen::VectorXd& f) {
  // Φᵀf; contact loads touch a few DOF, so sum only their rows when they are few.
  nonzero_.clear();
  for (Eigen::Index d = 0; d < f.size() && Eigen::Index(nonzero_.size()) * 8 < f.size(); ++d)
    if (f(d) != 0.0) nonzero_.push_back(d);
  if (Eigen::Index(nonzero_.size()) * 8 >= f.size()) return modes_.shapes.transpose() * f;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(modes_.shapes.cols());
  for (Eigen::Index d : nonzero_) p += f(d) * modes_.shapes.row(d).transpose();
  return p;
}

void ModalSuperposition::step(const Eigen::VectorXd& f_next) {
  advance_modal(modal_load(f_next));
  f_ = f_next;
}

void ModalSuperposition::advance_modal(const Eigen::VectorXd& p1) {
  for (int i = 0; i < int(coef_.size()); ++i) {
    const Coefficients& c = coef_[i];
    const double q = q_(i), qd = qd_(i);
    q_(i) = c.A * q + c.B * qd + c.C * p_(i) + c.D * p1(i);
    qd_(i) = c.Ap * q + c.Bp * qd + c.Cp * p_(i) + c.Dp * p1(i);
  }
  p_ = p1;
}

void ModalSuperposition::step_constant(const Eigen::VectorXd& f) {
  p_ = modal_load(f);  // the load of the step's start is the held one
  f_ = f;
  advance_modal(p_);
}

double ModalSuperposition::energy() const {
  return 0.5 * (qd_.squaredNorm() + q_.dot(modes_.omega2.cwiseProduct(q_)));
}

Eigen::VectorXd ModalSuperposition::displacement() const {
  Eigen::VectorXd u = modes_.shapes * q_;
  if (kfac_) {
    // Static response of the truncated modes: K⁻¹f − Σ φ_i φ_iᵀ f / ω_i².
    const Eigen::VectorXd full = kfac_->solve(f_);
    const Eigen::VectorXd kept =
        modes_.shapes * (modes_.omega2.cwiseInverse().asDiagonal() * (modes_.shapes.transpose() * f_));
    u += full - kept;
  }
  return u;
}

}  // namespace brash::fem
