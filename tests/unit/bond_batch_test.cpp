// The batched bond update (bond_batch.h) against update_bond, bond by bond: the same bits for every
// bond the batch completes, and every bond it leaves to update_bond done there. Bonds of random
// geometry, stored state and motion, including half turns of the frame, spins beyond the series
// limit, and finite, rate-dependent strengths near which some bonds fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "brash/dem/bond_batch.h"

using namespace brash::dem;

namespace {

struct Case {
  Bond bond;
  BondKinematics kin;
  int params = 0;
};

Vec3 random_vec(std::mt19937_64& g, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vec3(u(g), u(g), u(g));
}

Vec3 tangent(const Vec3& v, const Vec3& n) { return v - v.dot(n) * n; }

std::vector<BondParams> parameter_sets() {
  BondParams unbreakable;
  unbreakable.youngs_modulus = 1e9;
  unbreakable.shear_modulus = 0.4e9;
  unbreakable.damping_ratio = 0.1;
  BondParams finite = unbreakable;  // strengths some of the bonds below reach
  finite.tensile_strength = 4e5;
  finite.cohesion = 6e5;
  finite.friction_angle = 0.3;
  finite.compressive_strength = 2e6;
  BondParams rate = finite;  // rate-dependent (filter weight min(1, dt/τ))
  rate.rate_transition = 1e-3;
  rate.rate_time = 0.01;
  return {unbreakable, finite, rate};
}

std::vector<Case> random_cases(int n, const std::vector<BondParams>& sets, double dt) {
  std::mt19937_64 g(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Case> cases;
  for (int i = 0; i < n; ++i) {
    Case c;
    c.params = i % int(sets.size());
    const double r_a = 0.04 + 0.02 * u(g), r_b = 0.04 + 0.02 * u(g);
    const Vec3 x_a = random_vec(g, 1.0);
    const Vec3 x_b = x_a + (r_a + r_b) * random_vec(g, 1.0).normalized();
    c.bond = make_bond(i, i + n, c.params, sets[c.params], r_a, r_b, x_a, x_b);
    // Moved since it was made: stretched or squeezed by up to 1e-4 of its length, turned a little
    // (every 17th by half a turn, so that the frame flips).
    const Vec3 d = (x_b - x_a) * (1.0 + 2e-4 * (u(g) - 0.5));
    c.kin.x_a = x_a;
    c.kin.x_b = x_a + d;
    const Vec3 n_now = d.normalized();
    c.bond.normal = i % 17 == 0 ? Vec3(-n_now) : (n_now + random_vec(g, 1e-3)).normalized();
    c.bond.shear_force = tangent(random_vec(g, 1e3), c.bond.normal);
    c.bond.bend_moment = tangent(random_vec(g, 10.0), c.bond.normal);
    c.bond.twist_moment = 20.0 * (u(g) - 0.5);
    c.bond.strain_rate = 2e-3 * (u(g) - 0.5);
    // Every 13th spins beyond the series limit of the frame carry (|φ| = |ω·n| dt ≥ 1e-3).
    const double w_scale = i % 13 == 0 ? 3e-3 / dt : 2.0;
    c.kin.v_a = random_vec(g, 0.2), c.kin.v_b = random_vec(g, 0.2);
    c.kin.w_a = random_vec(g, w_scale), c.kin.w_b = random_vec(g, w_scale);
    c.kin.v_a_damp = c.kin.v_a + random_vec(g, 1e-3), c.kin.v_b_damp = c.kin.v_b + random_vec(g, 1e-3);
    c.kin.w_a_damp = c.kin.w_a + random_vec(g, 1e-2), c.kin.w_b_damp = c.kin.w_b + random_vec(g, 1e-2);
    c.kin.inv_mass_a = 1.0 / (4.0 + u(g)), c.kin.inv_mass_b = 1.0 / (4.0 + u(g));
    c.kin.inv_inertia_a = 1.0 / (4e-3 + 1e-3 * u(g)), c.kin.inv_inertia_b = 1.0 / (4e-3 + 1e-3 * u(g));
    cases.push_back(c);
  }
  return cases;
}

void expect_same(const Vec3& a, const Vec3& b, const char* what, int i) {
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]) << what << " of bond " << i << ", component " << k;
}

}  // namespace

TEST(BondBatch, EqualsUpdateBondBitForBit) {
  const double dt = 2e-5;
  const std::vector<BondParams> sets = parameter_sets();
  std::vector<BondConstants> constants;
  for (const BondParams& p : sets) constants.push_back(bond_constants(p));
  const std::vector<Case> cases = random_cases(1000, sets, dt);

  // One by one.
  std::vector<Bond> scalar_bonds;
  std::vector<BondResult> scalar_results;
  for (const Case& c : cases) {
    Bond b = c.bond;
    const BondDampers d = bond_dampers(b, sets[c.params], c.kin.inv_mass_a, c.kin.inv_mass_b,
                                       c.kin.inv_inertia_a, c.kin.inv_inertia_b);
    scalar_results.push_back(update_bond(b, sets[c.params], constants[c.params], d, c.kin, dt));
    scalar_bonds.push_back(b);
  }

  // Batched, with update_bond for the bonds the batch leaves to it.
  std::vector<Bond> batch_bonds;
  std::vector<BondResult> batch_results(cases.size());
  for (const Case& c : cases) batch_bonds.push_back(c.bond);
  // The particles' arrays: case i joins particles 2i and 2i + 1.
  std::vector<Vec3> x, v, w, v_damp, w_damp;
  for (const Case& c : cases) {
    x.push_back(c.kin.x_a), x.push_back(c.kin.x_b);
    v.push_back(c.kin.v_a), v.push_back(c.kin.v_b);
    w.push_back(c.kin.w_a), w.push_back(c.kin.w_b);
    v_damp.push_back(c.kin.v_a_damp), v_damp.push_back(c.kin.v_b_damp);
    w_damp.push_back(c.kin.w_a_damp), w_damp.push_back(c.kin.w_b_damp);
  }
  const BondParticles particles{x.data(), v.data(), w.data(), v_damp.data(), w_damp.data()};
  BondBatch B;
  int completed = 0, left = 0, breaks = 0;
  std::vector<int> completed_per_set(sets.size(), 0);
  int completed_half_turns = 0;
  for (std::size_t start = 0; start < cases.size(); start += BondBatch::kCapacity) {
    B.size = 0;
    for (std::size_t i = start; i < std::min(cases.size(), start + BondBatch::kCapacity); ++i) {
      const Case& c = cases[i];
      const BondDampers d = bond_dampers(c.bond, sets[c.params], c.kin.inv_mass_a, c.kin.inv_mass_b,
                                         c.kin.inv_inertia_a, c.kin.inv_inertia_b);
      B.push(int(i), c.bond, sets[c.params], constants[c.params], d, int(2 * i), int(2 * i + 1), dt);
    }
    batch_bond_updates(B, particles, dt);
    for (int k = 0; k < B.size; ++k) {
      const int i = B.tag[k];
      const Case& c = cases[i];
      if (B.scalar[k]) {
        const BondDampers d = bond_dampers(c.bond, sets[c.params], c.kin.inv_mass_a, c.kin.inv_mass_b,
                                           c.kin.inv_inertia_a, c.kin.inv_inertia_b);
        batch_results[i] = update_bond(batch_bonds[i], sets[c.params], constants[c.params], d, c.kin, dt);
        ++left;
      } else {
        B.store(k, batch_bonds[i]);
        batch_results[i] = B.result(k);
        ++completed;
        ++completed_per_set[c.params];
        completed_half_turns += i % 17 == 0;
      }
    }
  }

  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Bond &s = scalar_bonds[i], &b = batch_bonds[i];
    expect_same(s.normal, b.normal, "normal", int(i));
    expect_same(s.shear_force, b.shear_force, "shear force", int(i));
    expect_same(s.bend_moment, b.bend_moment, "bending moment", int(i));
    EXPECT_EQ(s.twist_moment, b.twist_moment) << i;
    EXPECT_EQ(s.normal_force, b.normal_force) << i;
    EXPECT_EQ(s.strain_rate, b.strain_rate) << i;
    EXPECT_EQ(s.broken, b.broken) << i;
    const BondResult &rs = scalar_results[i], &rb = batch_results[i];
    expect_same(rs.forces.force_a, rb.forces.force_a, "force on a", int(i));
    expect_same(rs.forces.torque_a, rb.forces.torque_a, "torque on a", int(i));
    expect_same(rs.forces.torque_b, rb.forces.torque_b, "torque on b", int(i));
    EXPECT_EQ(rs.dissipated, rb.dissipated) << i;
    EXPECT_EQ(rs.failure, rb.failure) << i;
    breaks += rs.failure != BondFailure::none;
  }
  // The cases exercise both paths: most bonds in the batch (of each parameter set, so the
  // strain-rate filter too), the fast spins (1 in 13) and the failures one by one; a half turn of
  // the frame (1 in 17) stays in the batch.
  RecordProperty("completed", completed), RecordProperty("left", left), RecordProperty("breaks", breaks);
  std::printf("batch: %d bonds, update_bond: %d (of which %d broke)\n", completed, left, breaks);
  EXPECT_GT(completed, 600);
  for (std::size_t k = 0; k < sets.size(); ++k) EXPECT_GT(completed_per_set[k], 100) << "parameter set " << k;
  EXPECT_GT(completed_half_turns, 20);
  EXPECT_GE(left, 1000 / 13);
  EXPECT_GT(breaks, 20);
  EXPECT_LT(breaks, left);
}
