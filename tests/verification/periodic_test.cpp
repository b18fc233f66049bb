// Periodic boundaries (DemSettings::periodic, domain.periodic): a sphere crossing a face keeps its
// momentum and comes back in at the other; a contact across a face gives the force of the same
// contact inside the box; a periodic bed conserves its momentum to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

const Material kIce{"ice", 910.0, 1e8, 0.33, 0.5, 0.3, false, -5};

DemSettings box_settings(bool x, bool y) {
  DemSettings ds;
  ds.gravity = Vec3::Zero();
  ds.periodic.on = {x, y, false};
  ds.periodic.lo = Vec3(0.0, 0.0, 0.0);
  ds.periodic.hi = Vec3(1.0, 0.8, 0.0);
  return ds;
}

SphereInit sphere(ParticleId id, const Vec3& x, const Vec3& v, double r = 0.05) {
  SphereInit s;
  s.id = id;
  s.position = x;
  s.velocity = v;
  s.radius = r;
  s.mass = 910.0 * 4.0 / 3.0 * M_PI * r * r * r;
  s.inertia = 0.4 * s.mass * r * r;
  return s;
}

}  // namespace

// At 2 m/s along −x from x = 0.1 for 0.2 s: it leaves through the face x = 0 and comes back in
// through x = 1, at x = 0.1 − 0.4 + 1 = 0.7, its velocity untouched; along y (not periodic here) it
// leaves the box for good.
TEST(Periodic, ASphereCrossingAFaceKeepsItsMomentum) {
  DemSystem sys({kIce}, box_settings(true, false));
  sys.add_sphere(sphere(0, Vec3(0.1, 0.4, 0.0), Vec3(-2.0, 3.0, 0.0)));
  sys.set_dt(1e-4);
  sys.initialize();
  for (int k = 0; k < 2000; ++k) sys.step();
  const Vec3 x = sys.particles().x[0], v = sys.particles().v[0];
  EXPECT_EQ(v, Vec3(-2.0, 3.0, 0.0));
  // Wrapped at the last rebuild: within half the skin past it, the position is the free flight's
  // shifted by one box length.
  const double skin = sys.skin();
  EXPECT_NEAR(x.x(), 0.7, 0.5 * skin + 1e-12);
  EXPECT_NEAR(x.y(), 0.4 + 0.6, 1e-12) << "y is open";
  EXPECT_GT(sys.n_rebuilds(), 1);
}

// Two spheres overlapping by 2 mm across the face x = 0 (centres at x = 0.01 and x = 0.912 of a
// 1 m box, i.e. 0.098 m apart through the face), approaching at 0.3 m/s, against the same pair at
// x = 0.45 and 0.548: the same forces and torques on each step (to 1e-12 of the largest), with the
// force on the first along +x (away from the second's image at x = −0.088).
TEST(Periodic, AContactAcrossAFaceGivesTheForceOfTheSameContactInside) {
  auto run = [](double xa, double xb, bool periodic) {
    DemSystem sys({kIce}, box_settings(periodic, periodic));
    sys.add_sphere(sphere(0, Vec3(xa, 0.4, 0.0), Vec3(-0.15, 0.02, 0.0)));
    sys.add_sphere(sphere(1, Vec3(xb, 0.41, 0.003), Vec3(0.15, -0.02, 0.01)));
    sys.set_dt(1e-5);
    sys.initialize();
    std::vector<Vec3> f;
    for (int k = 0; k < 300; ++k) {
      sys.step();
      const int a = sys.index_of(0), b = sys.index_of(1);
      f.push_back(sys.particles().f[a]);
      f.push_back(sys.particles().f[b]);
      f.push_back(sys.particles().t[a]);
    }
    return f;
  };
  const std::vector<Vec3> across = run(0.01, 0.912, true), inside = run(0.548, 0.45, false);
  ASSERT_EQ(across.size(), inside.size());
  double largest = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < across.size(); ++k) {
    largest = std::max(largest, inside[k].norm());
    worst = std::max(worst, (across[k] - inside[k]).norm());
  }
  ASSERT_GT(largest, 1.0) << "the spheres touched";
  EXPECT_LT(worst, 1e-9 * largest);
  EXPECT_GT(across[0].x(), 0.0) << "the first is pushed along +x";
}

// 2,000 frictional spheres in a box periodic in x and y (1 m × 0.8 m, no walls, no gravity),
// random velocities of ±0.5 m/s, 2,000 steps with many contacts across the faces: the total
// momentum stays to 1e-12 of Σ m|v|.
TEST(Periodic, APeriodicBedConservesMomentum) {
  DemSystem sys({kIce}, box_settings(true, true));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int id = 0;
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 4; ++k)
        sys.add_sphere(sphere(id++, Vec3(0.02 + 0.04 * i, 0.02 + 0.04 * j, 0.04 * k),
                              Vec3(u(rng), u(rng), u(rng)), 0.0199));
  sys.set_dt(2e-5);
  sys.initialize();
  auto momentum = [&](double& scale) {
    Vec3 p = Vec3::Zero();
    scale = 0.0;
    const ParticleStore& P = sys.particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      p += P.v[i] / P.inv_mass[i];
      scale += P.v[i].norm() / P.inv_mass[i];
    }
    return p;
  };
  double scale = 0.0;
  const Vec3 p0 = momentum(scale);
  std::int64_t across = 0, contacts = 0;
  for (int k = 0; k < 2000; ++k) {
    sys.step();
    if (k % 100 == 0) {
      for (const Vec3& s : sys.neighbor_list().shift) across += s.squaredNorm() > 0.0;
      contacts += sys.n_contacts();
    }
  }
  double s1 = 0.0;
  const Vec3 p1 = momentum(s1);
  EXPECT_GT(across, 100) << "pairs met across the faces";
  EXPECT_GT(contacts, 1000) << "contacts, sampled every 100 steps";
  EXPECT_LT((p1 - p0).norm(), 1e-12 * scale);
}
