// Bonds across periodic faces (DemSettings::periodic, BondNetwork::shift): a bond whose spheres lie
// on either side of a face joins the far sphere's minimum image. A ring of bonded spheres closed
// across the face vibrates at the periodic chain's frequency while it drifts through the faces; a
// bond across a face gives the forces and torques of the same bond inside the box; a bonded sheet
// closed across both faces conserves momentum while its bonds break.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

const Material kIce{"ice", 910.0, 1e9, 0.33, 0.5, 0.3, false, -5};
constexpr double kR = 0.05;

DemSettings box(bool x, bool y, double lx, double ly) {
  DemSettings ds;
  ds.gravity = Vec3::Zero();
  ds.periodic.on = {x, y, false};
  ds.periodic.lo = Vec3(0.0, 0.0, 0.0);
  ds.periodic.hi = Vec3(lx, ly, 0.0);
  return ds;
}

SphereInit sphere(ParticleId id, const Vec3& x, const Vec3& v) {
  SphereInit s;
  s.id = id;
  s.position = x;
  s.velocity = v;
  s.radius = kR;
  s.mass = 910.0 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  s.inertia = 0.4 * s.mass * kR * kR;
  return s;
}

BondParams elastic_bond() {
  BondParams p;
  p.youngs_modulus = 1e9;
  p.shear_modulus = 4e8;
  p.damping_ratio = 0.0;
  return p;
}

}  // namespace

// n = 12 spheres 2R apart on a ring along y, the box 12·2R long and periodic along y: the bond from
// the last sphere to the first crosses the face. Started in the standing wave u_j = a·sin(ωt)·
// sin(2πj/n) of the ring's first mode, drifting at −20 m/s along y (every sphere passes through
// the face y = 0, the ring is wrapped at about 15 rebuilds). A periodic chain of masses m and
// springs k has ω_m = 2·√(k/m)·sin(πm/n) (Brillouin, Wave Propagation in Periodic Structures, 1946,
// §2; k = E·A/L₀ of the bond's axial mode): the measured period, from the displacement's zero
// crossings over four periods, matches ω₁ within 0.2 % (velocity Verlet at dt = T₁/500 is off
// by (ωdt)²/24 = 7e-6). An open chain's lowest mode has 2·√(k/m)·sin(π/(2n)), half of it.
TEST(PeriodicBonds, ARingClosedAcrossAFaceVibratesAtThePeriodicChainsFrequency) {
  const int n = 12;
  const double L = n * 2.0 * kR, drift = -20.0, a = 1e-5;
  DemSystem sys({kIce}, box(false, true, 1.0, L));
  const int bp = sys.add_bond_params(elastic_bond());
  const SphereInit s0 = sphere(0, Vec3::Zero(), Vec3::Zero());
  const double area = M_PI * kR * kR, k = 1e9 * area / (2.0 * kR);
  const double omega = 2.0 * std::sqrt(k / s0.mass) * std::sin(M_PI / n);
  for (int j = 0; j < n; ++j) {
    const double v = a * omega * std::sin(2.0 * M_PI * j / n);
    sys.add_sphere(sphere(j, Vec3(0.5, (j + 0.5) * 2.0 * kR, 0.0), Vec3(0.0, drift + v, 0.0)));
  }
  for (int j = 0; j < n; ++j) sys.add_bond(BondRequest{j, (j + 1) % n, bp});
  const double period = 2.0 * M_PI / omega, dt = period / 500.0;
  sys.set_dt(dt);
  sys.initialize();
  ASSERT_EQ(sys.n_bonds_intact(), n) << "the bond across the face was made";
  // u_3 (sin(2π·3/12) = 1): its displacement from the drifting rest place, unwrapped by the
  // minimum image.
  const double y0 = 3.5 * 2.0 * kR;
  auto u3 = [&] {
    double d = sys.particles().x[std::size_t(sys.index_of(3))].y() - (y0 + drift * sys.time());
    return d - L * std::round(d / L);
  };
  std::vector<double> crossings;
  double prev = u3(), t_prev = sys.time();
  while (crossings.size() < 8 && sys.time() < 6.0 * period) {
    sys.step();
    const double u = u3(), t = sys.time();
    if ((prev < 0.0) != (u < 0.0) && t_prev > 0.1 * period)
      crossings.push_back(t_prev + (t - t_prev) * prev / (prev - u));
    prev = u;
    t_prev = t;
  }
  ASSERT_EQ(crossings.size(), 8u) << "four periods";
  const double measured = (crossings[7] - crossings[0]) / 3.5;
  EXPECT_NEAR(measured / period, 1.0, 2e-3)
      << "measured " << measured << " s, periodic chain " << period << " s";
  EXPECT_GT(sys.n_rebuilds(), 5) << "the ring drifted through the face";
  EXPECT_EQ(sys.n_bonds_intact(), n);
}

// Two bonded spheres across the face x = 0 of a 1 m box (centres at x = 0.95 and 0.05, 0.1 m apart
// through the face), spun, sheared and stretched, against the same bond inside the box: the same
// forces and torques on each step (to 1e-9 of the largest; only the positions' rounding differs).
TEST(PeriodicBonds, ABondAcrossAFaceGivesTheForcesOfTheSameBondInside) {
  auto run = [](double xa, double xb, bool periodic) {
    DemSystem sys({kIce}, box(periodic, periodic, 1.0, 0.8));
    const int bp = sys.add_bond_params(elastic_bond());
    SphereInit a = sphere(0, Vec3(xa, 0.4, 0.0), Vec3(0.3, 0.05, -0.02));
    SphereInit b = sphere(1, Vec3(xb, 0.4, 0.0), Vec3(-0.1, -0.05, 0.04));
    a.angular_velocity = Vec3(1.0, -2.0, 3.0);
    b.angular_velocity = Vec3(-0.5, 1.5, 2.0);
    sys.add_sphere(a);
    sys.add_sphere(b);
    sys.add_bond(BondRequest{0, 1, bp});
    sys.set_dt(1e-6);
    sys.initialize();
    std::vector<Vec3> f;
    for (int k = 0; k < 400; ++k) {
      sys.step();
      const int ia = sys.index_of(0), ib = sys.index_of(1);
      for (int i : {ia, ib}) {
        f.push_back(sys.particles().f[i]);
        f.push_back(sys.particles().t[i]);
      }
    }
    return f;
  };
  const std::vector<Vec3> across = run(0.95, 0.05, true), inside = run(0.45, 0.55, false);
  ASSERT_EQ(across.size(), inside.size());
  double largest = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < across.size(); ++k) {
    largest = std::max(largest, inside[k].norm());
    worst = std::max(worst, (across[k] - inside[k]).norm());
  }
  ASSERT_GT(largest, 1.0) << "the bond was loaded";
  EXPECT_LT(worst, 1e-9 * largest);
}

// A bonded sheet 10 × 8 cells × 2 layers filling a box periodic in x and y (every row and column
// closed across the faces: 2·10·8·2 + 10·8 = 400 bonds), with random velocities of ±2 m/s and weak
// bonds that break: the total momentum stays to 1e-12 of Σ m|v| over 3,000 steps, bonds break
// (through the scalar path and record_breaks), each recorded at its bond's midpoint.
TEST(PeriodicBonds, AClosedSheetConservesMomentumWhileItBreaks) {
  const int nx = 10, ny = 8, layers = 2;
  const double cell = 2.0 * kR;
  DemSystem sys({kIce}, box(true, true, nx * cell, ny * cell));
  BondParams p = elastic_bond();
  p.tensile_strength = 2e5;
  p.cohesion = 2e5;
  p.damping_ratio = 0.05;
  const int bp = sys.add_bond_params(p);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  auto id = [&](int i, int j, int k) { return ParticleId(((j * nx) + i) * layers + k); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < layers; ++k) {
        SphereInit s = sphere(id(i, j, k), Vec3((i + 0.5) * cell, (j + 0.5) * cell, k * cell),
                              Vec3(u(rng), u(rng), u(rng)));
        s.lattice = true;
        sys.add_sphere(s);
      }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < layers; ++k) {
        sys.add_bond(BondRequest{id(i, j, k), id((i + 1) % nx, j, k), bp});
        sys.add_bond(BondRequest{id(i, j, k), id(i, (j + 1) % ny, k), bp});
        if (k + 1 < layers) sys.add_bond(BondRequest{id(i, j, k), id(i, j, k + 1), bp});
      }
  sys.set_dt(2e-6);
  sys.initialize();
  ASSERT_EQ(sys.n_bonds_intact(), 400);
  auto momentum = [&](double& scale) {
    Vec3 m = Vec3::Zero();
    scale = 0.0;
    const ParticleStore& P = sys.particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      m += P.v[i] / P.inv_mass[i];
      scale += P.v[i].norm() / P.inv_mass[i];
    }
    return m;
  };
  double scale = 0.0;
  const Vec3 p0 = momentum(scale);
  int across = 0;
  for (std::size_t k = 0; k < sys.bonds().size(); ++k) across += sys.bond_shift(k).squaredNorm() > 0.0;
  EXPECT_EQ(across, ny * layers + nx * layers) << "the bonds closing each row and column";
  for (int k = 0; k < 3000; ++k) sys.step();
  double s1 = 0.0;
  const Vec3 p1 = momentum(s1);
  EXPECT_GT(sys.n_bonds_broken(), 20);
  EXPECT_LT((p1 - p0).norm(), 1e-12 * scale);
  // Each break at its bond's midpoint (within a radius of its sphere a, which moved less than
  // 2 cm since), not halfway across the box.
  const Periodic& P = sys.periodic();
  for (const BondEvent& e : sys.bond_events()) {
    const Vec3 x_a = sys.particles().x[std::size_t(sys.index_of(e.a))];
    const Vec3 d = x_a - e.position;
    EXPECT_LT((d + P.image_shift(d)).norm(), kR + 0.02);
  }
}
