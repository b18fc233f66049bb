// Time-step estimate (docs/design/PHYSICS.md §1.4).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {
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
  DemSettings s;
  s.contact.law = LawKind::linear;
  s.contact.parameters["linear_stiffness"] = 1e5;
  s.contact.parameters["tangential_ratio"] = 2.0 / 7.0;
  s.gravity = Vec3::Zero();
  DemSystem sys({linear_material()}, s);
  const int n = 40;
  const double r = 0.01, m = 0.01;
  for (int i = 0; i < n; ++i) {
    SphereInit p;
    p.id = i;
    p.position = Vec3(2 * r * i, 0, 0);
    p.radius = r;
    p.mass = m;
    p.inertia = 0.4 * m * r * r;
    sys.add_sphere(p);
  }
  sys.initialize();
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
