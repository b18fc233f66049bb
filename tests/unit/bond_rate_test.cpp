// The strain-rate-dependent bond strength (docs/physics-choices.md §31): the factor's two branches
// and the filter of the bond's axial strain rate, on one bond with closed-form kinematics.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/bond.h"

using namespace brash::dem;

TEST(BondRate, FactorBranches) {
  BondParams p;
  EXPECT_EQ(rate_factor(p, 10.0), 1.0) << "rate_transition = 0: rate-independent";
  p.rate_transition = 1e-3;
  p.rate_exponent = 0.22;
  p.brittle_ratio = 0.5;
  EXPECT_NEAR(rate_factor(p, 1e-4), std::pow(0.1, 0.22), 1e-14);
  EXPECT_NEAR(rate_factor(p, -1e-4), std::pow(0.1, 0.22), 1e-14) << "either sign";
  EXPECT_NEAR(rate_factor(p, 0.0), std::pow(1e-3, 0.22), 1e-14) << "held three decades below";
  EXPECT_EQ(rate_factor(p, 1e-3), 0.5);
  EXPECT_EQ(rate_factor(p, 1.0), 0.5);
}

// Two spheres pulled apart at a constant relative speed u: after many filter times the bond's
// filtered rate is u/L₀ (first-order filter of a constant: 1 − (1 − dt/τ)^n of it after n steps).
TEST(BondRate, FilterConvergesToTheAxialStrainRate) {
  BondParams p;
  p.youngs_modulus = 1e9;
  p.shear_modulus = 0.4e9;
  p.rate_transition = 1.0;
  p.rate_time = 1e-3;
  const double R = 0.05, u = 1e-3, dt = 1e-5;
  Bond b = make_bond(0, 1, 0, p, R, R, Vec3::Zero(), Vec3(2 * R, 0, 0));
  BondKinematics k;  // Eigen vectors start uninitialized: every velocity zero but b's
  k.v_a = k.w_a = k.w_b = k.v_a_damp = k.w_a_damp = k.w_b_damp = Vec3::Zero();
  k.inv_mass_a = k.inv_mass_b = 1.0;
  k.inv_inertia_a = k.inv_inertia_b = 1.0;
  const int n = 1000;  // 10 τ
  for (int s = 0; s < n; ++s) {
    k.x_a = Vec3::Zero();
    k.x_b = Vec3(2 * R + u * dt * (s + 1), 0, 0);
    k.v_b = k.v_b_damp = Vec3(u, 0, 0);
    update_bond(b, p, k, dt);
  }
  const double expected = u / (2 * R) * (1.0 - std::pow(1.0 - dt / p.rate_time, n));
  EXPECT_NEAR(b.strain_rate, expected, 1e-12 * u / (2 * R));
  EXPECT_NEAR(b.strain_rate, u / (2 * R), 1e-4 * u / (2 * R));
}
