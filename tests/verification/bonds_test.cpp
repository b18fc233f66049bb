// Parallel bonds against beam theory and their failure criteria (docs/design/PHYSICS.md §1.2, issue 5):
// - a cantilever of N = 20 bonded spheres in a row (sphere 0 held in all 6 DOF, load P at the centre
//   of the last, L = (N−1)·2R) deflects P·L³/(3·E_b·I_b) + P·L/(G_b·A_b) (Euler–Bernoulli plus the
//   bonds' shear springs, which carry G_b·A_b/L₀ each) within 5 %;
// - a bonded bar pulled apart breaks when the force per bond area reaches σ_t, within 2 %;
// - a bond sheared breaks at τ_c = c − σ·tan φ (σ tension positive), with and without a normal
//   stress, within 2 %; the break is recorded with its mode.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

constexpr double kR = 0.05, kRho = 910.0, kE = 1e9, kNu = 0.3;

std::unique_ptr<DemSystem> make_system(double dt) {
  Material ice{"ice", kRho, kE, kNu, 0.3, 0.2, false, -5};
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = dt;
  return std::make_unique<DemSystem>(std::vector<Material>{ice}, s);
}

SphereInit lattice_sphere(ParticleId id, const Vec3& x, bool fixed = false) {
  SphereInit p;
  p.id = id;
  p.position = x;
  p.radius = kR;
  p.mass = kRho * 8 * kR * kR * kR;
  p.inertia = 2.0 / 3.0 * p.mass * kR * kR;
  p.lattice = true;
  p.fixed = fixed;
  return p;
}

BondParams params(double sigma_t = INFINITY, double cohesion = INFINITY, double phi = 0.0,
                  double zeta = 0.2) {
  BondParams b;
  b.youngs_modulus = kE;
  b.shear_modulus = kE / (2 * (1 + kNu));
  b.damping_ratio = zeta;
  b.tensile_strength = sigma_t;
  b.cohesion = cohesion;
  b.friction_angle = phi;
  return b;
}

}  // namespace

TEST(Bonds, CantileverDeflectsAsBeamTheoryPlusBondShear) {
  const int N = 20;
  auto sys = make_system(2e-5);
  const int bp = sys->add_bond_params(params());
  for (int k = 0; k < N; ++k) sys->add_sphere(lattice_sphere(k, Vec3(2 * kR * k, 0, 0), k == 0));
  for (int k = 0; k + 1 < N; ++k) sys->add_bond(BondRequest{k, k + 1, bp});
  sys->initialize();
  const double L = (N - 1) * 2 * kR, P = 4.0;
  const double Rb = kR, A = M_PI * Rb * Rb, I = M_PI * std::pow(Rb, 4) / 4, G = kE / (2 * (1 + kNu));
  const double expected = P * L * L * L / (3 * kE * I) + P * L / (G * A);
  // Load raised smoothly over 2 s (≈ 7 periods of the first mode) so little vibration is left; the
  // deflection is then averaged over 1 s.
  const double ramp = 2.0;
  double sum = 0.0;
  int count = 0;
  while (sys->time() < ramp + 1.0) {
    const double t = sys->time();
    const double f = t < ramp ? 0.5 * (1 - std::cos(M_PI * t / ramp)) : 1.0;
    sys->set_applied_force(N - 1, Vec3(0, 0, -P * f));
    sys->step();
    if (sys->time() > ramp) {
      sum += -sys->particles().x[sys->index_of(N - 1)].z();
      ++count;
    }
  }
  const double deflection = sum / count;
  EXPECT_NEAR(deflection / expected, 1.0, 0.05) << "deflection " << deflection << " m, expected " << expected;
  // The discrete chain's closed form (midpoint rule of the curvature integral): (1 − 1/(4n²)), n = N − 1.
  EXPECT_NEAR(deflection / expected, 1.0 - 1.0 / (4.0 * 19 * 19), 0.01);
  EXPECT_EQ(sys->n_bonds_broken(), 0);
}

TEST(Bonds, BarInTensionBreaksAtTensileStrength) {
  const double sigma_t = 1.0e6, v = 2e-3;
  const int N = 5;
  auto sys = make_system(2e-5);
  const int bp = sys->add_bond_params(params(sigma_t, INFINITY, 0.0, 0.5));
  for (int k = 0; k < N; ++k)
    sys->add_sphere(lattice_sphere(k, Vec3(2 * kR * k, 0, 0), k == 0 || k == N - 1));
  for (int k = 0; k + 1 < N; ++k) sys->add_bond(BondRequest{k, k + 1, bp});
  sys->initialize();
  sys->particles().v[sys->index_of(N - 1)] = Vec3(v, 0, 0);  // pulled at a constant speed
  const double A = M_PI * kR * kR;
  double last_force = 0.0;
  while (sys->n_bonds_broken() == 0 && sys->time() < 2.0) {
    last_force = sys->particles().f[sys->index_of(0)].x();  // the held end is pulled towards +x
    sys->step();
  }
  // Every bond of the uniform bar carries the same force: one or more break in the same step.
  ASSERT_GE(sys->n_bonds_broken(), 1);
  EXPECT_NEAR(last_force / A / sigma_t, 1.0, 0.02);
  ASSERT_EQ(sys->bond_events().size(), std::size_t(sys->n_bonds_broken()));
  for (const BondEvent& e : sys->bond_events()) {
    EXPECT_EQ(e.mode, BondFailure::tension);
    EXPECT_EQ(e.time, sys->bond_events()[0].time);
  }
  // Once broken the pair interacts by contact only: the two ends of the break drift apart.
  const BondEvent ev = sys->bond_events()[0];
  auto gap = [&] {
    return (sys->particles().x[sys->index_of(ev.b)] - sys->particles().x[sys->index_of(ev.a)]).norm();
  };
  const double g0 = gap();
  for (int k = 0; k < 5000; ++k) sys->step();
  EXPECT_GT(gap(), g0);
}

namespace {

// Two held spheres: b first pressed towards a to a normal stress (σ < 0 is compression), then moved
// sideways; returns the shear stress F_s/A felt by a just before the bond breaks, and the mode.
std::pair<double, BondFailure> shear_to_failure(double cohesion, double phi, double sigma_normal) {
  auto sys = make_system(2e-5);
  const int bp = sys->add_bond_params(params(INFINITY, cohesion, phi));
  sys->add_sphere(lattice_sphere(0, Vec3(0, 0, 0), true));
  sys->add_sphere(lattice_sphere(1, Vec3(2 * kR, 0, 0), true));
  sys->add_bond(BondRequest{0, 1, bp});
  sys->initialize();
  const double A = M_PI * kR * kR, kn = kE * A / (2 * kR);
  const int b = sys->index_of(1);
  if (sigma_normal != 0.0) {
    const double dx = sigma_normal * A / kn;  // extension for the wanted normal force
    const int steps = 1000;
    sys->particles().v[b] = Vec3(dx / (steps * sys->dt()), 0, 0);
    for (int k = 0; k < steps; ++k) sys->step();
  }
  sys->particles().v[b] = Vec3(0, 1e-3, 0);
  double tau = 0.0;
  while (sys->n_bonds_broken() == 0 && sys->time() < 5.0) {
    tau = std::abs(sys->particles().f[sys->index_of(0)].y()) / A;
    sys->step();
  }
  const BondFailure mode = sys->bond_events().empty() ? BondFailure::none : sys->bond_events()[0].mode;
  return {tau, mode};
}

}  // namespace

TEST(Bonds, ShearBreaksAtCohesionWithoutNormalStress) {
  const double c = 2.0e6;
  const auto [tau, mode] = shear_to_failure(c, 30.0 * M_PI / 180.0, 0.0);
  EXPECT_EQ(mode, BondFailure::shear);
  EXPECT_NEAR(tau / c, 1.0, 0.02);
}

TEST(Bonds, ShearStrengthFollowsMohrCoulomb) {
  const double c = 2.0e6, phi = 30.0 * M_PI / 180.0;
  for (double sigma : {-3.0e6, 1.0e6}) {  // compression raises, tension lowers the shear strength
    const auto [tau, mode] = shear_to_failure(c, phi, sigma);
    const double tau_c = c - sigma * std::tan(phi);
    EXPECT_EQ(mode, BondFailure::shear) << "σ = " << sigma;
    EXPECT_NEAR(tau / tau_c, 1.0, 0.02) << "σ = " << sigma << " Pa: τ at break " << tau << ", τ_c " << tau_c;
  }
}

TEST(Bonds, EnergyOfAVibratingBondedChainIsConserved) {
  // No damping, no breaks: kinetic + bond elastic energy stays constant (velocity Verlet, small dt).
  auto sys = make_system(1e-5);
  const int bp = sys->add_bond_params(params(INFINITY, INFINITY, 0.0, 0.0));
  for (int k = 0; k < 6; ++k) {
    SphereInit s = lattice_sphere(k, Vec3(2 * kR * k, 0, 0));
    s.velocity = Vec3(0.0, 0.01 * std::sin(k), 0.02 * std::cos(k));
    s.angular_velocity = Vec3(0.1 * k, -0.05, 0.02 * k);
    sys->add_sphere(s);
  }
  for (int k = 0; k + 1 < 6; ++k) sys->add_bond(BondRequest{k, k + 1, bp});
  sys->initialize();
  const double e0 = sys->energy().mechanical();
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    sys->step();
    worst = std::max(worst, std::abs(sys->energy().residual));
  }
  EXPECT_LT(worst / e0, 1e-3) << "energy " << e0 << " J, worst residual " << worst;
}
