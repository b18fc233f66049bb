// Identities of the contact kernel (PHYSICS.md §1.1).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/contact_kernel.h"

using namespace brash::dem;

namespace {
PairParams params(double mu, double gamma) {
  PairParams p;
  p.e_star = 1e9;
  p.g_star = 4e8;
  p.friction = mu;
  p.gamma = gamma;
  p.valid = true;
  return p;
}
}  // namespace

// Hertz (1882): F = 4/3 E* √R* δ^{3/2}; S_n = dF/dδ; energy = ∫F dδ.
TEST(ContactKernel, HertzElasticPartIsConsistent) {
  HertzMindlinLaw law;
  const double e = 1e9, g = 4e8, r = 0.05, d = 1e-4;
  const NormalElastic a = law.normal(e, g, r, d);
  EXPECT_NEAR(a.force, 4.0 / 3.0 * e * std::sqrt(r) * std::pow(d, 1.5), 1e-9 * a.force);
  const double h = 1e-9;
  const NormalElastic b = law.normal(e, g, r, d + h), c = law.normal(e, g, r, d - h);
  EXPECT_NEAR(a.normal_stiffness, (b.force - c.force) / (2 * h), 1e-6 * a.normal_stiffness);
  EXPECT_NEAR(a.force, (b.energy - c.energy) / (2 * h), 1e-6 * a.force);
  EXPECT_NEAR(a.tangential_stiffness, 8.0 * g * std::sqrt(r * d), 1e-9 * a.tangential_stiffness);
}

TEST(ContactKernel, NeverAttractiveAndCoulombBounded) {
  HertzMindlinLaw law;
  const PairParams p = params(0.3, 0.8);
  ContactGeometry g{Vec3(1, 0, 0), 1e-5, 0.05, 0.05};
  ContactBody b{0.5, 0.025, 0.0};
  ContactHistory h;
  ContactResult r;
  // Separating fast: the damper would pull; the force must be zero instead.
  ContactKinematics k{Vec3(-5, 3, 0), Vec3::Zero(), Vec3(5, 0, 0), Vec3::Zero()};
  contact_force(law, p, g, k, b, 1e-5, h, r);
  EXPECT_EQ(r.normal_force, 0.0);
  EXPECT_EQ(r.force_i.norm(), 0.0);
  // Approaching and sliding: |F_t| ≤ μ F_n and F_t opposes the sliding of i relative to j.
  ContactKinematics k2{Vec3(0.1, 3, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int s = 0; s < 100; ++s) contact_force(law, p, g, k2, b, 1e-5, h, r);
  const Vec3 ft = r.force_i + r.normal_force * g.normal;
  EXPECT_LE(ft.norm(), 0.3 * r.normal_force * (1 + 1e-12));
  EXPECT_LT(ft.y(), 0.0);
  EXPECT_NEAR(ft.norm(), 0.3 * r.normal_force, 1e-9 * r.normal_force);
  EXPECT_GE(r.dissipated, 0.0);
}

// Torques: both bodies feel the tangential force at the same contact point, so the total angular
// momentum change about any point is zero: x_i × F + T_i + x_j × (−F) + T_j = 0.
TEST(ContactKernel, AngularMomentumBalance) {
  HertzMindlinLaw law;
  const PairParams p = params(0.5, 0.3);
  const Vec3 xi(0.1, -0.2, 0.3), n = Vec3(1, 2, -0.5).normalized();
  const double ri = 0.05, rj = 0.03, delta = 2e-4;
  const Vec3 xj = xi + (ri + rj - delta) * n;
  ContactGeometry g{n, delta, ri - delta / 2, rj - delta / 2};
  ContactBody b{0.2, ri * rj / (ri + rj), 0.0};
  ContactHistory h;
  h.xi = Vec3(1e-6, -2e-6, 3e-7);
  ContactKinematics k{Vec3(0.3, 0.1, 0), Vec3(1, 2, 3), Vec3(-0.2, 0, 0.4), Vec3(-3, 1, 0)};
  ContactResult r;
  contact_force(law, p, g, k, b, 1e-5, h, r);
  const Vec3 total = xi.cross(r.force_i) + r.torque_i + xj.cross(-r.force_i) + r.torque_j;
  EXPECT_LT(total.norm(), 1e-12 * (r.force_i.norm() * 1.0 + 1e-30));
}
