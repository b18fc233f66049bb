// Shell dynamics (docs/design/VERIFICATION.md): cantilever tube frequencies against beam theory, the modal solver
// against a dense generalized eigensolver, a free mesh's six rigid-body modes, and the transient
// schemes: Newmark's energy conservation, the static mean and first-mode period of a step response,
// HHT-α's numerical damping against its amplification matrix, and modal superposition against
// Newmark.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "brash/fem/modal_solver.h"
#include "brash/fem/shell_model.h"
#include "brash/fem/static_solver.h"
#include "brash/fem/transient.h"

using namespace brash::fem;

namespace {

const ShellMaterial kSteel{2.1e11, 0.3, 7850.0};

// Cantilever tube, mid-surface radius r, wall t, length L, clamped at z = 0.
ShellModel tube(double r, double t, double L, int elements, MassKind mass = MassKind::consistent) {
  CylinderMeshSpec spec;
  spec.outer_diameter = 2 * r + t;
  spec.thickness = t;
  spec.height = L;
  spec.base_z = 0.0;
  spec.elements = elements;
  ShellModel model(make_cylinder_mesh(spec), t, kSteel);
  for (int n : model.mesh().group("base")->nodes) model.fix_all(n);
  model.assemble(mass);
  return model;
}

// Distinct values of a sorted list (degenerate pairs within `rel` counted once).
std::vector<double> distinct(const Eigen::VectorXd& f, double rel = 0.01) {
  std::vector<double> out;
  for (int k = 0; k < f.size(); ++k)
    if (out.empty() || f(k) > out.back() * (1 + rel)) out.push_back(f(k));
  return out;
}

// Lateral load P/n_top at each top node (x direction), as a free-DOF vector.
Eigen::VectorXd top_load(const ShellModel& m, double P) {
  const auto& top = m.mesh().group("top")->nodes;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.n_dof());
  for (int n : top) f(6 * n) = P / double(top.size());
  return m.restrict_to_free(f);
}

// Mean x displacement of the top nodes.
double top_x(const ShellModel& m, const Eigen::VectorXd& u_free) {
  const auto& top = m.mesh().group("top")->nodes;
  double s = 0;
  for (int n : top) s += u_free(m.free_index(n, 0));
  return s / double(top.size());
}

}  // namespace

// Beam theory (Euler–Bernoulli, thin-walled tube: I = πr³t, A = 2πrt): f_i = (β_iL)²/(2πL²)·√(EI/ρA),
// β_iL = 1.875104, 4.694091; L = 3.2 m ≥ 30 outer diameters (0.105 m). Tolerance 2 %.
TEST(ShellDynamics, CantileverTubeBendingFrequencies) {
  const double r = 0.05, t = 0.005, L = 3.2;
  ShellModel m = tube(r, t, L, 20800);  // 32 facets around: the polygon lowers f by < 0.4 %
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 6);
  const std::vector<double> f = distinct(modes.frequency());
  const double c = std::sqrt(kSteel.youngs_modulus * r * r / (2.0 * kSteel.density));
  const double f1 = std::pow(1.875104, 2) / (2 * M_PI * L * L) * c,
               f2 = std::pow(4.694091, 2) / (2 * M_PI * L * L) * c;
  std::printf("tube: f1 = %.4f Hz (beam %.4f), f2 = %.4f Hz (beam %.4f)\n", f[0], f1, f[1], f2);
  EXPECT_NEAR(f[0], f1, 0.02 * f1);
  EXPECT_NEAR(f[1], f2, 0.02 * f2);
  // Mass normalization.
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(modes.shapes.col(k).dot(m.mass() * modes.shapes.col(k)), 1.0, 1e-10);
}

TEST(ShellDynamics, ModalSolverMatchesDenseEigensolver) {
  ShellModel m = tube(0.05, 0.005, 0.4, 120);
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 8);
  const Eigen::MatrixXd K(m.stiffness()), M(m.mass());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(K, M);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(modes.omega2(k), dense.eigenvalues()(k), 1e-8 * dense.eigenvalues()(k)) << "mode " << k;
  }
}

TEST(ShellDynamics, FreeMeshHasExactlySixZeroEnergyModes) {
  CylinderMeshSpec spec{0.55, 0.01, 0.6, 0.0, 96, 0.0, 0.0};
  ShellModel m(make_cylinder_mesh(spec), 0.01, kSteel);
  m.assemble(MassKind::lumped);
  const Eigen::MatrixXd K(m.stiffness());
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  const double top = es.eigenvalues().maxCoeff();
  int zeros = 0;
  for (int k = 0; k < K.rows(); ++k) {
    EXPECT_GT(es.eigenvalues()(k), -1e-10 * top);
    if (std::abs(es.eigenvalues()(k)) < 1e-9 * top) ++zeros;
  }
  EXPECT_EQ(zeros, 6);
  // The free structure's modes come from a negative shift.
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 8, -10.0);
  for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(modes.omega2(k)), 1e-6 * modes.omega2(7));
  EXPECT_GT(modes.omega2(6), 1.0);
}

// Undamped Newmark (average acceleration) conserves ½vᵀMv + ½uᵀKu exactly for a linear system;
// released from a static deflection, the energy changes by less than 1e-8 (relative) per step.
TEST(ShellDynamics, NewmarkConservesEnergy) {
  ShellModel m = tube(0.05, 0.005, 0.8, 600);
  const Eigen::VectorXd f = top_load(m, 1000.0);
  const Eigen::VectorXd u0 = StaticSolver(m.stiffness()).solve(f);
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 1);
  const double T1 = 2 * M_PI / std::sqrt(modes.omega2(0));
  NewmarkIntegrator nm(m.stiffness(), m.mass(), Rayleigh{}, T1 / 50.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.n_free());
  nm.initialize(u0, zero, zero);
  auto energy = [&]() {
    return 0.5 * nm.velocity().dot(m.mass() * nm.velocity()) +
           0.5 * nm.displacement().dot(m.stiffness() * nm.displacement());
  };
  double prev = energy();
  const double e0 = prev;
  for (int s = 0; s < 300; ++s) {
    nm.step(zero);
    const double e = energy();
    ASSERT_LT(std::abs(e - prev) / e0, 1e-8) << "step " << s;
    prev = e;
  }
}

// A suddenly applied tip load: the response oscillates about the static deflection (mean within
// 0.5 %) with the first-mode period (within 0.5 %). Δt = T1/100, 20 periods, undamped.
TEST(ShellDynamics, StepLoadMeanAndPeriod) {
  ShellModel m = tube(0.05, 0.005, 1.0, 800);
  const Eigen::VectorXd f = top_load(m, 1000.0);
  const double u_static = top_x(m, StaticSolver(m.stiffness()).solve(f));
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 1);
  const double T1 = 2 * M_PI / std::sqrt(modes.omega2(0));
  const double dt = T1 / 100.0;
  NewmarkIntegrator nm(m.stiffness(), m.mass(), Rayleigh{}, dt);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.n_free());
  nm.initialize(zero, zero, f);
  std::vector<double> u{0.0};
  for (int s = 0; s < 2000; ++s) {
    nm.step(f);
    u.push_back(top_x(m, nm.displacement()));
  }
  double mean = 0;
  for (std::size_t k = 1; k < u.size(); ++k) mean += 0.5 * (u[k - 1] + u[k]);
  mean /= double(u.size() - 1);
  EXPECT_NEAR(mean, u_static, 0.005 * std::abs(u_static));
  std::vector<double> up;  // upward crossings of the static value
  for (std::size_t k = 1; k < u.size(); ++k)
    if (u[k - 1] < u_static && u[k] >= u_static)
      up.push_back(dt * (k - 1 + (u_static - u[k - 1]) / (u[k] - u[k - 1])));
  ASSERT_GT(up.size(), 10u);
  const double period = (up.back() - up.front()) / double(up.size() - 1);
  std::printf("step load: mean %.6e (static %.6e), period %.6f s (T1 %.6f s)\n", mean, u_static, period, T1);
  EXPECT_NEAR(period, T1, 0.005 * T1);
}

namespace {
// Amplification matrix of HHT-α for ü + ω²u = 0 with unit step (Ω = ωΔt), from the scheme's
// defining equations written in u (not a) as unknown: state (u, Δt·v, Δt²·a).
Eigen::Matrix3d hht_amplification(double Omega, double alpha) {
  const double g = 0.5 - alpha, b = 0.25 * (1 - alpha) * (1 - alpha), W = Omega * Omega;
  // Unknowns x1 = (u1, V1, A1) with V = Δt v, A = Δt² a:
  //   A1 + (1+α)W u1 − αW u0 = 0;  u1 − bA1 = u0 + V0 + (½ − b)A0;  V1 − gA1 = V0 + (1 − g)A0.
  Eigen::Matrix3d L, R;
  L << (1 + alpha) * W, 0, 1, 1, 0, -b, 0, 1, -g;
  R << alpha * W, 0, 0, 1, 1, 0.5 - b, 0, 1, 1 - g;
  return L.inverse() * R;
}

double damping_from_root(std::complex<double> lam) {
  const double lr = std::log(std::abs(lam)), ph = std::abs(std::arg(lam));
  return -lr / std::sqrt(ph * ph + lr * lr);
}
}  // namespace

// HHT-α's algorithmic damping ratio at ωΔt = 1 and 10 (α = −0.05, −0.1, −0.3): measured from a free
// vibration of a one-DOF system (the principal roots fitted to u_{n+2} = p u_{n+1} + q u_n after the
// spurious root has decayed) within 1 % of the value from the scheme's amplification matrix.
TEST(ShellDynamics, HhtAlgorithmicDampingMatchesTheory) {
  for (double alpha : {-0.05, -0.1, -0.3}) {
    for (double Omega : {1.0, 10.0}) {
      const double w = 2.0, dt = Omega / w;
      Eigen::SparseMatrix<double> K(1, 1), M(1, 1);
      K.insert(0, 0) = w * w;
      M.insert(0, 0) = 1.0;
      NewmarkIntegrator nm(K, M, Rayleigh{}, dt, alpha);
      nm.initialize(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
      std::vector<double> u;
      for (int s = 0; s < 60; ++s) {
        nm.step(zero);
        u.push_back(nm.displacement()(0));
      }
      // Least squares over the last 40 steps (scaled to avoid underflow of strongly damped cases).
      Eigen::MatrixXd A(38, 2);
      Eigen::VectorXd y(38);
      for (int k = 0; k < 38; ++k) {
        const double s = 1.0 / std::abs(u[20 + k + 1]);
        A(k, 0) = u[20 + k + 1] * s;
        A(k, 1) = u[20 + k] * s;
        y(k) = u[20 + k + 2] * s;
      }
      const Eigen::Vector2d pq = A.colPivHouseholderQr().solve(y);
      const std::complex<double> disc = std::sqrt(std::complex<double>(pq(0) * pq(0) + 4 * pq(1)));
      const std::complex<double> lam = 0.5 * (pq(0) + disc);
      const double measured = damping_from_root(lam);
      Eigen::EigenSolver<Eigen::Matrix3d> es(hht_amplification(Omega, alpha));
      std::complex<double> principal = es.eigenvalues()(0);
      for (int k = 0; k < 3; ++k)
        if (std::abs(es.eigenvalues()(k).imag()) > std::abs(principal.imag()))
          principal = es.eigenvalues()(k);
      const double theory = damping_from_root(principal);
      std::printf("HHT α = %.2f, ωΔt = %4.1f: ζ measured %.6f, theory %.6f\n", alpha, Omega, measured,
                  theory);
      EXPECT_NEAR(measured, theory, 0.01 * theory);
    }
  }
}

// Modal superposition with 20 modes and the static correction against Newmark (Δt = T1/400) for a
// step tip load with 2 % damping (Rayleigh for Newmark fitted at f1 and f3; the same ζ_i per mode
// from that Rayleigh fit for the modal model): top displacement within 1 % of the peak.
TEST(ShellDynamics, ModalSuperpositionMatchesNewmark) {
  ShellModel m = tube(0.05, 0.005, 1.0, 800);
  const Eigen::VectorXd f = top_load(m, 1000.0);
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 20);
  const Eigen::VectorXd freq = modes.frequency();
  const Rayleigh ray = rayleigh_damping(0.02, freq(0), freq(2));
  Eigen::VectorXd zeta(20);
  for (int k = 0; k < 20; ++k) zeta(k) = std::min(0.99, ray.ratio_at(freq(k)));
  const double T1 = 1.0 / freq(0), dt = T1 / 400.0;
  NewmarkIntegrator nm(m.stiffness(), m.mass(), ray, dt);
  ModalSuperposition ms(modes, zeta, dt, &m.stiffness());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.n_free());
  nm.initialize(zero, zero, f);
  ms.initialize(zero, zero, m.mass(), f);
  double peak = 0, worst = 0;
  for (int s = 0; s < 800; ++s) {
    nm.step(f);
    ms.step(f);
    const double a = top_x(m, nm.displacement()), b = top_x(m, ms.displacement());
    peak = std::max(peak, std::abs(a));
    worst = std::max(worst, std::abs(a - b));
  }
  std::printf("modal vs Newmark: worst difference %.3e of peak %.3e (%.3f %%)\n", worst, peak,
              100 * worst / peak);
  EXPECT_LT(worst, 0.01 * peak);
}

// The exact piecewise-linear update reproduces the closed-form damped step response of one mode.
TEST(ShellDynamics, ModalUpdateIsExactForStepLoad) {
  Modes one;
  one.omega2 = Eigen::VectorXd::Constant(1, 25.0);
  one.shapes = Eigen::MatrixXd::Ones(1, 1);
  const double z = 0.05, w = 5.0, dt = 0.37;
  ModalSuperposition ms(one, Eigen::VectorXd::Constant(1, z), dt);
  Eigen::SparseMatrix<double> M(1, 1);
  M.insert(0, 0) = 1.0;
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 2.0);
  ms.initialize(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), M, p);
  const double wd = w * std::sqrt(1 - z * z);
  for (int s = 1; s <= 50; ++s) {
    ms.step(p);
    const double t = s * dt;
    const double exact =
        2.0 / 25.0 *
        (1 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
    EXPECT_NEAR(ms.modal_coordinates()(0), exact, 1e-12);
  }
}

TEST(ShellDynamics, CentralDifferenceRefusesStepAboveCritical) {
  ShellModel m = tube(0.05, 0.005, 0.4, 120, MassKind::lumped);
  const double w2 = max_frequency_squared(m.stiffness(), m.mass().diagonal().cwiseInverse());
  const double dt_crit = 2.0 / std::sqrt(w2);
  EXPECT_THROW(CentralDifference(m.stiffness(), m.mass(), Rayleigh{}, 1.01 * dt_crit), std::invalid_argument);
  CentralDifference cd(m.stiffness(), m.mass(), Rayleigh{}, 0.9 * dt_crit);
  const Eigen::VectorXd f = top_load(m, 100.0), zero = Eigen::VectorXd::Zero(m.n_free());
  cd.initialize(zero, zero, f);
  for (int s = 0; s < 2000; ++s) cd.step(f);
  EXPECT_TRUE(cd.displacement().allFinite());
  EXPECT_LT(cd.displacement().norm(), 10.0 * StaticSolver(m.stiffness()).solve(f).norm());
}
