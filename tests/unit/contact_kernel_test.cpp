// Identities of the contact kernel (docs/design/PHYSICS.md §1.1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "brash/dem/contact_batch.h"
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

// The batched kernel (contact_batch.h, SIMD lanes) gives the one-contact kernel's numbers bit for
// bit: random contacts that stick and slip, with and without history, for both laws, including the
// pair geometry formed from centres, radii and inverse masses. With `crushing`, every third contact
// has a crushing pressure (low enough that most of those yield), some with a plastic overlap
// already, some fresh, and the plastic overlaps and crushing work must agree too.
template <class Law>
void expect_batch_equals_scalar(const Law& law, bool crushing = false) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  ContactBatch batch;
  batch.crushing = crushing;
  std::vector<ContactResult> expected;
  std::vector<Vec3> expected_xi;
  std::vector<double> expected_plastic;
  int yielded = 0;
  for (int c = 0; c < ContactBatch::kCapacity; ++c) {
    PairParams p = params(c % 3 == 0 ? 0.0 : 0.6 * pos(rng), 0.5 * pos(rng));
    p.tangential_damping_scale = std::sqrt(4.0 * p.g_star / p.e_star);
    const double ri = 0.02 + 0.05 * pos(rng), rj = 0.02 + 0.05 * pos(rng);
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    const double dist = (ri + rj) * (1.0 - 0.01 * pos(rng));
    const Vec3 xi_pos(u(rng), u(rng), u(rng)), xj_pos = xi_pos + dist * n;
    const double inv_mi = 1.0 + pos(rng), inv_mj = c % 5 == 0 ? 0.0 : 1.0 + pos(rng);
    const ContactKinematics k{Vec3(u(rng), u(rng), u(rng)), 10.0 * Vec3(u(rng), u(rng), u(rng)),
                              Vec3(u(rng), u(rng), u(rng)), 10.0 * Vec3(u(rng), u(rng), u(rng))};
    ContactHistory h;
    if (c % 4 != 0) h.xi = 1e-5 * Vec3(u(rng), u(rng), u(rng)) * (c % 7 == 0 ? 100.0 : 1.0);
    if (crushing && c % 3 != 1) {
      p.crush_pressure = 1e4 * (1.0 + pos(rng));
      p.crush_face = c % 4 < 2;  // both areas: the cell's face and the contact's
      h.plastic = c % 2 == 0 ? kFreshContact : 1e-4 * pos(rng);
    }
    const double plastic_before = h.plastic;
    batch.push_pair(c, 0, 1, xi_pos, xj_pos, ri, rj, inv_mi, inv_mj, k.v_i, k.w_i, k.v_j, k.w_j, h.xi, p,
                    h.plastic, 4.0 * std::min(ri, rj) * std::min(ri, rj));
    // The same contact through the pair loop's formulas and the one-contact kernel.
    const Vec3 d = xj_pos - xi_pos;
    const double dd = d.norm();
    const double overlap = ri + rj - dd;
    const ContactGeometry g{d * (1.0 / dd), overlap, ri - 0.5 * overlap, rj - 0.5 * overlap};
    const ContactBody b{1.0 / (inv_mi + inv_mj), ri * rj / (ri + rj), 0.0,
                        4.0 * std::min(ri, rj) * std::min(ri, rj)};
    ContactResult r;
    contact_force(law, p, g, k, b, 1e-4, h, r);
    expected.push_back(r);
    expected_xi.push_back(h.xi);
    expected_plastic.push_back(h.plastic);
    if (crushing && p.crushing() && h.plastic != plastic_before) ++yielded;
  }
  pair_geometry(batch);
  batch_contact_forces(law, batch, 1e-4);
  int slipping = 0;
  for (int c = 0; c < batch.size; ++c) {
    const ContactResult r = batch.result(c);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(r.force_i[a], expected[c].force_i[a]) << "contact " << c;
      EXPECT_EQ(r.torque_i[a], expected[c].torque_i[a]) << "contact " << c;
      EXPECT_EQ(r.torque_j[a], expected[c].torque_j[a]) << "contact " << c;
      EXPECT_EQ(batch.history(c)[a], expected_xi[c][a]) << "contact " << c;
    }
    EXPECT_EQ(r.normal_force, expected[c].normal_force);
    EXPECT_EQ(r.dissipated, expected[c].dissipated);
    if (crushing) {
      EXPECT_EQ(r.crushed, expected[c].crushed) << "contact " << c;
      if (batch.crush[c] < 1e300) EXPECT_EQ(batch.plastic[c], expected_plastic[c]) << "contact " << c;
    }
    const Vec3 ft = r.force_i + r.normal_force * batch.normal(c);
    if (ft.norm() >= batch.friction[c] * r.normal_force * (1 - 1e-12)) ++slipping;
  }
  EXPECT_GT(slipping, 10);                              // both branches of the slider are exercised
  if (!crushing) EXPECT_LT(slipping, batch.size - 10);  // capped normal forces: most crushing ones slip
  if (crushing) EXPECT_GT(yielded, 20);                 // the crushing branch is exercised
}

TEST(ContactKernel, BatchEqualsOneByOneHertz) { expect_batch_equals_scalar(HertzMindlinLaw{}); }
TEST(ContactKernel, BatchEqualsOneByOneHertzCrushing) { expect_batch_equals_scalar(HertzMindlinLaw{}, true); }
TEST(ContactKernel, BatchEqualsOneByOneConeCrushing) { expect_batch_equals_scalar(ConeLaw{1.0}, true); }
TEST(ContactKernel, BatchEqualsOneByOneLinear) {
  expect_batch_equals_scalar(LinearSpringLaw{5e5, 2.0 / 7.0});
}
