// Rigid floes in the DEM (DemSystem::bodies, dem/rigid_body.h) against closed forms: a floe of lattice
// cells floats at the draft ρ_i/ρ_w·h and is stable in roll; drifts in a current as the drag of its
// exposed faces predicts (docs/design/PHYSICS.md §1.3), and as the same floe of unbreakable bonds does.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

constexpr double kRhoIce = 910.0, kRhoWater = 1025.0;

struct FloeSpec {
  int nx = 6, ny = 4, layers = 2;
  double R = 0.05;
  bool rigid = true;
  Vec3 velocity = Vec3::Zero();
  double lift = 0.0;  // m above the floating equilibrium
  double roll = 0.0;  // rad about x, through the floe's centre
};

// A rectangular floe of nx × ny × layers lattice cells (2R)³, the face neighbours requested as
// bonds (for a rigid floe: covered faces), floating in still water or a current.
DemSystem make_floe(const FloeSpec& f, const WaterSettings& water) {
  DemSettings ds;
  ds.water = water;
  ds.water.enabled = true;
  Material ice{"ice", kRhoIce, 1e8, 0.33, 0.3, 0.3, false, -5};
  DemSystem sys({ice}, ds);
  const double h = 2.0 * f.R * f.layers, draft = kRhoIce / kRhoWater * h;
  const double z_bottom = water.level - draft + f.lift;
  const double cell = 2.0 * f.R, mass = kRhoIce * cell * cell * cell;
  const Vec3 centre(0.5 * f.nx * cell, 0.5 * f.ny * cell, z_bottom + 0.5 * h);
  const Quat turn(Eigen::AngleAxisd(f.roll, Vec3::UnitX()));
  auto id = [&](int i, int j, int k) { return ParticleId((i * f.ny + j) * f.layers + k); };
  for (int i = 0; i < f.nx; ++i)
    for (int j = 0; j < f.ny; ++j)
      for (int k = 0; k < f.layers; ++k) {
        SphereInit s;
        s.id = id(i, j, k);
        const Vec3 p((i + 0.5) * cell, (j + 0.5) * cell, z_bottom + f.R + cell * k);
        s.position = centre + turn * (p - centre);
        s.velocity = f.velocity;
        s.radius = f.R;
        s.mass = mass;
        s.inertia = 2.0 / 3.0 * mass * f.R * f.R;
        s.floe = 0;
        s.lattice = true;
        s.rigid = f.rigid;
        sys.add_sphere(s);
      }
  BondParams bp;  // unbreakable (infinite strengths)
  bp.youngs_modulus = 1e8;
  bp.shear_modulus = 1e8 / (2.0 * 1.33);
  const int params = sys.add_bond_params(bp);
  for (int i = 0; i < f.nx; ++i)
    for (int j = 0; j < f.ny; ++j)
      for (int k = 0; k < f.layers; ++k) {
        if (i + 1 < f.nx) sys.add_bond({id(i, j, k), id(i + 1, j, k), params});
        if (j + 1 < f.ny) sys.add_bond({id(i, j, k), id(i, j + 1, k), params});
        if (k + 1 < f.layers) sys.add_bond({id(i, j, k), id(i, j, k + 1), params});
      }
  return sys;
}

}  // namespace

// Heave from 2 cm above equilibrium: the cell model's buoyancy is linear in the draft, so the floe
// oscillates about z = z_w − ρ_i/ρ_w·h (bottom) and the form drag of its bottom faces damps it; the
// time mean of its bottom over the last 10 s of 30 s is the analytic draft within 0.5 mm. No pairs
// and no bonds within the rigid floe.
TEST(RigidFloe, FloatsAtTheAnalyticDraft) {
  FloeSpec f;
  f.lift = 0.02;
  WaterSettings w;
  DemSystem sys = make_floe(f, w);
  sys.set_dt(2e-4);
  sys.initialize();
  ASSERT_EQ(sys.bodies().size(), 1u);
  EXPECT_EQ(sys.neighbor_list().n_pairs(), 0u);
  EXPECT_EQ(sys.bonds().size(), 0u);
  const double h = 4.0 * f.R, draft = kRhoIce / kRhoWater * h;
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 150000; ++k) {
    sys.step();
    if (k >= 100000) {
      sum += sys.bodies()[0].x.z() - 0.5 * h;  // the bottom
      ++n;
    }
  }
  EXPECT_NEAR(sum / n, -draft, 5e-4);
  EXPECT_LT(std::abs(sys.bodies()[0].x.z() - 0.5 * h + draft), 0.02) << "damped";
}

// Rolled by 0.1 rad about its long axis, a floe 6 cells long and 4 wide (wider than thick: the
// metacentre lies above the centre of mass) rights itself: it rolls back and forth about level
// (the mean of its signed roll over the last 10 of 20 s within 0.005 rad of zero, both signs
// reached), its roll never grows past the start (the form drag damps it) and does not capsize.
TEST(RigidFloe, IsStableInRoll) {
  FloeSpec f;
  f.roll = 0.1;
  WaterSettings w;
  DemSystem sys = make_floe(f, w);
  sys.set_dt(2e-4);
  sys.initialize();
  double largest = 0.0, sum = 0.0, lowest = 0.0, highest = 0.0;
  int n = 0;
  for (int k = 0; k < 100000; ++k) {
    sys.step();
    const RigidBody& b = sys.bodies()[0];
    // The roll: the angle of the floe's thickness axis (the largest moment, axis 3) from vertical,
    // signed about x.
    Vec3 up = b.q * Vec3::UnitZ();
    if (up.z() < 0.0) up = -up;
    const double roll = std::atan2(-up.y(), up.z());
    largest = std::max(largest, std::abs(roll));
    if (k >= 50000) {
      sum += roll;
      ++n;
      lowest = std::min(lowest, roll);
      highest = std::max(highest, roll);
    }
  }
  EXPECT_LT(largest, 0.1 * 1.02);
  EXPECT_NEAR(sum / n, 0.0, 5e-3);
  EXPECT_LT(lowest, -0.01);
  EXPECT_GT(highest, 0.01);
}

// A one-layer floe at rest in a current u along x: all its forces act at one height, so it only
// translates, M·dv/dt = k·(u − v)² with k = ½ρ_w·(C_f·n_y·2R·d + C_s·n_x·n_y·4R²): the form drag of
// the upstream faces (wet height d = ρ_i/ρ_w·2R) and the skin drag of the bottoms. Closed form
// u − v(t) = u / (1 + k·u·t/M); within 1e-4 of u over 20 s. The same floe of unbreakable bonds drifts
// the same way (within 1e-3 of u).
TEST(RigidFloe, DriftsInACurrentAsItsFacesDrag) {
  FloeSpec f;
  f.layers = 1;
  WaterSettings w;
  w.current = Vec3(0.2, 0.0, 0.0);
  const double R = f.R, d = kRhoIce / kRhoWater * 2.0 * R, u = w.current.x();
  const double M = kRhoIce * std::pow(2.0 * R, 3) * f.nx * f.ny;
  const double k =
      0.5 * kRhoWater * (w.form_drag * f.ny * 2.0 * R * d + w.skin_drag * f.nx * f.ny * 4.0 * R * R);
  DemSystem rigid = make_floe(f, w);
  f.rigid = false;
  DemSystem bonded = make_floe(f, w);
  const double dt = 1e-4;
  for (DemSystem* s : {&rigid, &bonded}) {
    s->set_dt(dt);
    s->initialize();
  }
  auto mean_vx = [](const DemSystem& s) {
    double v = 0.0;
    for (const Vec3& vi : s.particles().v) v += vi.x();
    return v / double(s.particles().size());
  };
  double worst = 0.0, worst_bonded = 0.0;
  for (int n = 1; n <= 200000; ++n) {
    rigid.step();
    bonded.step();
    if (n % 1000) continue;
    const double t = n * dt, v = u - u / (1.0 + k * u * t / M);
    worst = std::max(worst, std::abs(rigid.bodies()[0].v.x() - v));
    worst_bonded = std::max(worst_bonded, std::abs(mean_vx(bonded) - mean_vx(rigid)));
  }
  EXPECT_LT(worst, 1e-4 * u);
  EXPECT_LT(worst_bonded, 1e-3 * u);
  EXPECT_NEAR(mean_vx(rigid), rigid.bodies()[0].v.x(), 1e-12) << "the spheres move with the body";
}
