// Time-step estimate (docs/design/PHYSICS.md §1.4).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {
// A row of n equal spheres (or lattice cubes) of radius r and mass m touching along x.
DemSystem touching_row(const Material& mat, const DemSettings& s, int n, double r, double m, double inertia,
                       bool lattice = false) {
  DemSystem sys({mat}, s);
  for (int i = 0; i < n; ++i) {
    SphereInit p;
    p.id = i;
    p.position = Vec3(2.0 * r * i, 0, 0);
    p.radius = r;
    p.mass = m;
    p.inertia = inertia;
    p.lattice = lattice;
    sys.add_sphere(p);
  }
  sys.initialize();
  return sys;
}

// Linear springs of stiffness 1e5 N/m, k_t = (2/7)·k_n, no gravity.
DemSettings linear_settings() {
  DemSettings s;
  s.contact.law = LawKind::linear;
  s.contact.parameters["linear_stiffness"] = 1e5;
  s.contact.parameters["tangential_ratio"] = 2.0 / 7.0;
  s.gravity = Vec3::Zero();
  return s;
}

Material linear_material() {
  Material m;
  m.name = "m";
  m.density = 1000.0;
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.25;
  m.restitution = 1.0;
  m.friction = 0.0;
  return m;
}
}  // namespace

// A chain of N equal masses joined by linear springs k, ends free: the translational spectrum is
// ω² = (2k/m)(1 − cos(πj/N)), j = 0…N−1 (Allen & Tildesley); tangential springs k_t = κk with
// rotation make the largest mode of the full 6-DOF system; power iteration must find at least the
// longitudinal maximum and not exceed the Gershgorin bound.
TEST(TimeStep, PowerIterationOnAChain) {
  const int n = 40;
  const double r = 0.01, m = 0.01;
  DemSystem sys = touching_row(linear_material(), linear_settings(), n, r, m, 0.4 * m * r * r);
  const TimeStepEstimate e = sys.estimate_time_step(0.1, 200);
  const double k = 1e5;
  const double omega_long = std::sqrt(2 * k / m * (1 - std::cos(M_PI * (n - 1) / n)));
  // Tangential mode with rotation: per spring k_t(2/m + 2r²/I) = k_t(2/m + 5/m); with neighbours on
  // both sides up to twice that (Gershgorin).
  const double kt = 2.0 / 7.0 * k;
  const double gersh = std::max(4 * k / m, 2 * kt * (2 / m + 2 * r * r / (0.4 * m * r * r)));
  EXPECT_GE(e.omega_power, omega_long * 0.999);
  EXPECT_LE(e.omega_power, std::sqrt(gersh) * 1.0001);
  EXPECT_NEAR(e.omega_max, std::max(1.1 * e.omega_power, e.omega_pair), 1e-9 * e.omega_max);
  EXPECT_NEAR(e.dt_crit, 2.0 / e.omega_max, 1e-12);  // no damping: ζ = 0
  // Linear contact time π√(m*/k) with m* = m/2.
  EXPECT_NEAR(e.contact_time, M_PI * std::sqrt(0.5 * m / k), 1e-12);
}

TEST(TimeStep, CriticalStepLoweredForDamping) {
  EXPECT_NEAR(critical_step(1000.0, 0.0), 2e-3, 1e-15);
  EXPECT_NEAR(critical_step(1000.0, 0.5), 2e-3 * (std::sqrt(1.25) - 0.5), 1e-15);
}

// A crushing contact is loaded to its cap p_c·A however slowly it closes: its Hertz springs there,
// k_n = 2E*a and k_t = 8G*a with a = √(R*·δ) at the overlap where (4/3)E*√R*·δ^{3/2} = p_c·(2r)²
// (docs/failure-laws.md "Local crushing"; Johnson 1985 for Hertz–Mindlin), set the pair bound where
// they are stiffer than at the impact: ω_pair² = k_t·(2/m + 2r²/I) (the tangential mode with
// rotation, above the normal 2k_n/m for ν = 0.3), to 1e-12; and the step shrinks by the ratio of
// the two stiffnesses' roots (power iteration, 1e-6).
TEST(TimeStep, CrushingContactTakesItsSpringsAtTheCap) {
  Material mat = linear_material();
  mat.youngs_modulus = 1e8;
  mat.poisson_ratio = 0.3;
  DemSettings s;
  s.gravity = Vec3::Zero();
  const double r = 0.05, m = 1.0, I = 0.4 * m * r * r, v = 0.1;
  const double e_star = mat.youngs_modulus / (2.0 * (1.0 - 0.09));
  const double g_star = mat.youngs_modulus / (4.0 * (2.0 - 0.3) * 1.3);
  const double r_star = 0.5 * r;
  auto omega_pair = [&](double delta) {
    return std::sqrt(8.0 * g_star * std::sqrt(r_star * delta) * (2 / m + 2 * r * r / I));
  };
  const double d_impact = std::pow(15.0 * 0.5 * m * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  DemSystem plain = touching_row(mat, s, 2, r, m, I);
  const TimeStepEstimate e0 = plain.estimate_time_step(v, 300);
  EXPECT_NEAR(e0.omega_pair, omega_pair(d_impact), 1e-12 * e0.omega_pair);

  mat.crushing_pressure = 2e6;
  const double cap = mat.crushing_pressure * 4.0 * r * r;
  const double d_cap = std::cbrt(std::pow(0.75 * cap / (e_star * std::sqrt(r_star)), 2.0));
  ASSERT_GT(d_cap, 2.0 * d_impact);  // a cap well above the impact's force
  DemSystem crushing = touching_row(mat, s, 2, r, m, I);
  const TimeStepEstimate e1 = crushing.estimate_time_step(v, 300);
  EXPECT_NEAR(e1.omega_pair, omega_pair(d_cap), 1e-12 * e1.omega_pair);
  EXPECT_NEAR(e1.dt_crit / e0.dt_crit, std::pow(d_impact / d_cap, 0.25), 1e-6);
}

// Two lattice cubes (I = (2/3)·m·r²) with cell rolling: their rolling spring k_r = k·r²/3 (the
// face's, Jiang et al. 2005) adds k_r·(1/I + 1/I) = k/m to the pair bound, 2k/m without it (linear
// springs, k_t = (2/7)·k: the normal mode is the larger), to 1e-12; power iteration stays below
// the bound (Weyl's inequality).
TEST(TimeStep, CellRollingSpringInTheBound) {
  DemSettings s = linear_settings();
  const double r = 0.05, m = 1.0, k = 1e5;
  for (const bool rolling : {false, true}) {
    s.contact.cell_rolling = rolling;
    DemSystem sys = touching_row(linear_material(), s, 2, r, m, 2.0 / 3.0 * m * r * r, true);
    const TimeStepEstimate e = sys.estimate_time_step(0.1, 300);
    EXPECT_NEAR(e.omega_pair, std::sqrt((rolling ? 3.0 : 2.0) * k / m), 1e-12 * e.omega_pair) << rolling;
    EXPECT_LE(e.omega_power, e.omega_pair * (1.0 + 1e-9)) << rolling;
  }
}

// A sphere resting on a floor with linear springs (k_t = k_n, no damping, no slip) and a tangential
// velocity: its tangential spring with the sphere's rotation is one undamped mode,
// ω_t² = k_t·(1/m + R²/I). The spring advances by the drift's displacement (ContactKinematics), so
// velocity Verlet's limit holds: stable below ω_t·dt = 2 (at 1.9 the speed never exceeds its start
// by 1 %), unstable above (at 2.1 it grows past 10×), and the oscillation keeps its amplitude (at
// ω_t·dt = 0.5, within 1 % over its last 2,000 steps of 20,000). Advanced by the predicted velocity
// instead, the same mode was stable only to √2 and lost e^(−π·ω_t·dt) of its energy per period.
TEST(TimeStep, TangentialSpringKeepsTheCentralDifferenceLimitAndItsAmplitude) {
  const double r = 0.01, m = 0.01, k = 1e5, v0 = 1e-3;
  const double omega_t = std::sqrt(k * (1 / m + r * r / (0.4 * m * r * r)));
  auto largest_speed = [&](double omega_dt, int from) {
    DemSettings s = linear_settings();
    s.contact.parameters["tangential_ratio"] = 1.0;
    s.gravity = Vec3(0, 0, -9.81);
    Material mat = linear_material();
    mat.friction = 1e3;
    Material floor = mat;
    floor.name = "floor";
    DemSystem sys({mat, floor}, s);
    SphereInit p;
    p.position = Vec3(0, 0, r - m * 9.81 / k);
    p.radius = r;
    p.mass = m;
    p.inertia = 0.4 * m * r * r;
    p.velocity = Vec3(v0, 0, 0);
    sys.add_sphere(p);
    sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitZ(), 1});
    sys.initialize();
    sys.set_dt(omega_dt / omega_t);
    double v_max = 0.0;
    for (int step = 0; step < 20000; ++step) {
      sys.step();
      if (step >= from) v_max = std::max(v_max, sys.particles().v[0].norm());
    }
    return v_max;
  };
  EXPECT_LT(largest_speed(1.9, 0), 1.01 * v0);
  EXPECT_GT(largest_speed(2.1, 0), 10.0 * v0);
  EXPECT_NEAR(largest_speed(0.5, 18000), v0, 0.01 * v0);
}
