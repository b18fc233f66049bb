// The bond's stored shear force and bending moment turn with the bond (Potyondy & Cundall 2004, eq. 8
// and after): a rigid motion of the pair rotates them and changes neither length; and the dashpot
// coefficients cached per bond are 2ζ√(k/(1/m_a + 1/m_b)) and 2ζ√(k/(1/I_a + 1/I_b)).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/bond.h"

using namespace brash::dem;

namespace {
BondParams params() {
  BondParams p;
  p.youngs_modulus = 1e9;
  p.shear_modulus = 0.4e9;
  p.damping_ratio = 0.2;
  return p;
}
BondKinematics at_rest(const Vec3& xa, const Vec3& xb) {
  BondKinematics k;
  k.x_a = xa;
  k.x_b = xb;
  k.v_a = k.w_a = k.v_b = k.w_b = k.v_a_damp = k.w_a_damp = k.v_b_damp = k.w_b_damp = Vec3::Zero();
  k.inv_mass_a = 2.0, k.inv_mass_b = 3.0, k.inv_inertia_a = 50.0, k.inv_inertia_b = 70.0;
  return k;
}
}  // namespace

TEST(BondFrame, DampersAreTheClosedForm) {
  const BondParams p = params();
  const Bond b = make_bond(0, 1, 0, p, 0.05, 0.04, Vec3::Zero(), Vec3(0.09, 0, 0));
  const BondDampers d = bond_dampers(b, p, 2.0, 3.0, 50.0, 70.0);
  EXPECT_DOUBLE_EQ(d.c_n, 2 * 0.2 * std::sqrt(b.k_n / 5.0));
  EXPECT_DOUBLE_EQ(d.c_s, 2 * 0.2 * std::sqrt(b.k_s / 5.0));
  EXPECT_DOUBLE_EQ(d.c_b, 2 * 0.2 * std::sqrt(b.k_b / 120.0));
  EXPECT_DOUBLE_EQ(d.c_t, 2 * 0.2 * std::sqrt(b.k_t / 120.0));
  const BondDampers fixed = bond_dampers(b, p, 0.0, 0.0, 0.0, 0.0);  // both spheres held: no dashpot
  EXPECT_EQ(fixed.c_n, 0.0);
  EXPECT_EQ(fixed.c_b, 0.0);
}

// The pair turned rigidly by θ about z (b moved on its circle about a, nothing else moving): the
// stored shear force and bending moment come out turned by θ, their lengths kept, perpendicular to
// the new normal. Then a spin ω about the bond axis for one step turns them by ω·dt about it.
TEST(BondFrame, RigidTurnAndSpinCarryTheStoredForces) {
  const BondParams p = params();
  const double L = 0.1, theta = 0.3, dt = 1e-5;
  Bond b = make_bond(0, 1, 0, p, 0.05, 0.05, Vec3::Zero(), Vec3(L, 0, 0));
  b.shear_force = Vec3(0, 2.0, 1.0);
  b.bend_moment = Vec3(0, -0.5, 3.0);
  const Vec3 nb(std::cos(theta), std::sin(theta), 0);
  const Eigen::AngleAxisd turn(theta, Vec3::UnitZ());
  const Vec3 fs = turn * b.shear_force, mb = turn * b.bend_moment;
  update_bond(b, p, at_rest(Vec3::Zero(), L * nb), dt);
  EXPECT_NEAR((b.shear_force - fs).norm(), 0.0, 1e-12 * fs.norm());
  EXPECT_NEAR((b.bend_moment - mb).norm(), 0.0, 1e-12 * mb.norm());
  EXPECT_NEAR(b.shear_force.dot(nb), 0.0, 1e-12);
  const double omega = 40.0;
  BondKinematics k = at_rest(Vec3::Zero(), L * nb);
  k.w_a = k.w_b = k.w_a_damp = k.w_b_damp = omega * nb;
  // Spheres spinning together about the axis: no relative rotation, the points of the bond's centre
  // move with both spheres (v = ω × r with r = ±L/2 n is zero along n), so only the spin acts.
  const Eigen::AngleAxisd spin(omega * dt, nb);
  const Vec3 fs2 = spin * b.shear_force, mb2 = spin * b.bend_moment;
  update_bond(b, p, k, dt);
  EXPECT_NEAR((b.shear_force - fs2).norm(), 0.0, 1e-12 * fs2.norm());
  EXPECT_NEAR((b.bend_moment - mb2).norm(), 0.0, 1e-12 * mb2.norm());
}
