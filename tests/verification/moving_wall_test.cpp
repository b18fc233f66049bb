// Moving walls (a plate pushing a field's edge, docs/scenes.md `[[wall]] velocity`).
// - Galilean invariance: a sphere hit by a wall moving at u leaves with u + (its velocity after the
//   same collision, seen from the wall, against a wall at rest), for a damped frictional oblique
//   impact; the two runs differ only by round-off of the shifted positions (1e-12 relative; the gap
//   is not a whole number of steps, or round-off could move the first touch by one step).
// - Elastic push (e = 1, μ = 0): a sphere at rest leaves a wall moving at u with 2u (the wall's
//   mass is infinite), to O(dt²) (1e-4); the wall's work ½·m·(2u)² is /energy/external_work and the
//   energy balance closes (residual below 1e-6 of the work).
// - The neighbour mask follows the wall: a wall that starts far beyond the skin from a sphere still
//   reaches it (a rebuild once the wall has moved half the skin).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

SphereInit sphere(Vec3 x, Vec3 v, double r) {
  SphereInit s;
  s.id = 0;
  s.position = x;
  s.velocity = v;
  s.radius = r;
  s.mass = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;
  s.inertia = 0.4 * s.mass * r * r;
  return s;
}

struct Outcome {
  Vec3 v, w;
  EnergyReport energy;
  bool touched = false;
};

// One sphere of radius 0.01 m at x0 with velocity v0 and a wall through the origin, normal +x,
// moving at u; steps until the contact is over (or `steps`).
Outcome collide(Vec3 x0, Vec3 v0, Vec3 u, double e, double mu, int steps = 40000) {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 2e-6;
  s.skin = 0.002;
  DemSystem sys({Material{"m", 1000.0, 1e7, 0.3, e, mu, false, -5}}, s);
  sys.add_sphere(sphere(x0, v0, 0.01));
  sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitX(), 0, u});
  sys.initialize();
  Outcome o;
  for (int k = 0; k < steps; ++k) {
    sys.step();
    const bool now = sys.n_contacts() > 0;
    if (o.touched && !now) break;
    o.touched = o.touched || now;
  }
  o.v = sys.particles().v[0];
  o.w = sys.particles().w[0];
  o.energy = sys.energy();
  return o;
}

}  // namespace

TEST(MovingWall, CollisionIsGalileanInvariant) {
  // At rest: the sphere comes in at (−0.4, 0.3, 0) onto the wall. Moving: the wall at u = (0.6, 0.2, 0),
  // the sphere at rest relative to the wall's frame's start plus the same relative velocity.
  const Vec3 rel(-0.4, 0.3, 0.0), u(0.6, 0.2, 0.0), x0(0.01053, 0.0, 0.0);
  const Outcome fixed = collide(x0, rel, Vec3::Zero(), 0.5, 0.3);
  const Outcome moving = collide(x0, rel + u, u, 0.5, 0.3);
  ASSERT_TRUE(fixed.touched);
  ASSERT_TRUE(moving.touched);
  EXPECT_GT(fixed.v.x(), 0.0) << "it bounced";
  EXPECT_GT(std::abs(fixed.w.z()), 1.0) << "friction set it turning";
  EXPECT_LT((moving.v - u - fixed.v).norm(), 1e-12 * rel.norm());
  EXPECT_LT((moving.w - fixed.w).norm(), 1e-12 * fixed.w.norm());
}

TEST(MovingWall, ElasticPushGivesTwiceTheWallSpeedAndItsWork) {
  const double u = 0.5, r = 0.01, m = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;
  // The sphere at rest 10 skins (2 cm) beyond the wall's reach: the wall must come to it.
  const Outcome o = collide(Vec3(r + 0.02, 0.0, 0.0), Vec3::Zero(), Vec3(u, 0.0, 0.0), 1.0, 0.0);
  ASSERT_TRUE(o.touched) << "the moving wall reached the sphere";
  EXPECT_NEAR(o.v.x(), 2.0 * u, 1e-4 * u);
  const double work = 0.5 * m * 4.0 * u * u;
  EXPECT_NEAR(o.energy.external_work, work, 1e-4 * work);
  EXPECT_LT(std::abs(o.energy.residual), 1e-6 * work);
}

// Driven walls (docs/ice-bodies.md "Driven walls"): a plate of mass M pushed by F_d along its
// velocity's direction, its speed within ±|velocity|.
// - Alone, it runs at its top speed: point = p₀ + u·t exactly (the drive only presses it on the cap).
// - Against a sphere held by a fixed wall it comes to rest where the sphere carries F_d: both
//   contacts at the Hertz overlap δ = (3F_d/(4E*√R))^(2/3) (E* of the pair), the plate at
//   x_fixed + 2R − 2δ; to 1e-6 of δ after the damped contacts have settled. The energy balance
//   closes (the plate's work on the sphere is external work; residual below 1e-6 of it).
TEST(MovingWall, DrivenPlateRunsAtItsTopSpeedAndHoldsItsDriveForce) {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 2e-6;
  s.skin = 0.002;
  const double r = 0.01, E = 1e7, nu = 0.3, f_d = 0.5;
  {  // alone
    DemSystem sys({Material{"m", 1000.0, E, nu, 0.3, 0.0, false, -5}}, s);
    sys.add_sphere(sphere(Vec3(1.0, 0.0, 0.0), Vec3::Zero(), r));
    Wall plate{Vec3::Zero(), Vec3::UnitX(), 0, Vec3(0.2, 0.0, 0.0)};
    plate.drive_force = f_d;
    plate.mass = 0.01;
    sys.add_wall(plate);
    sys.initialize();
    for (int k = 0; k < 1000; ++k) sys.step();
    EXPECT_NEAR(sys.walls()[0].point.x(), 0.2 * sys.time(), 1e-12);
    EXPECT_EQ(sys.walls()[0].velocity.x(), 0.2);
  }
  // Held: fixed wall at x = 0 (normal +x), the sphere touching it, the plate coming from x = 2R + 1 mm
  // (normal −x) at 0.05 m/s at most.
  DemSystem sys({Material{"m", 1000.0, E, nu, 0.3, 0.0, false, -5}}, s);
  sys.add_sphere(sphere(Vec3(r, 0.0, 0.0), Vec3::Zero(), r));
  sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitX(), 0});
  Wall plate{Vec3(2.0 * r + 0.001, 0.0, 0.0), -Vec3::UnitX(), 0, Vec3(-0.05, 0.0, 0.0)};
  plate.drive_force = f_d;
  plate.mass = 0.01;
  sys.add_wall(plate);
  sys.initialize();
  while (sys.time() < 2.0) sys.step();
  const double e_star = 1.0 / (2.0 * (1.0 - nu * nu) / E);
  const double delta = std::pow(3.0 * f_d / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_NEAR(sys.walls()[1].point.x(), 2.0 * r - 2.0 * delta, 1e-6 * delta);
  EXPECT_NEAR(sys.particles().x[0].x(), r - delta, 1e-6 * delta);
  EXPECT_LT(std::abs(sys.walls()[1].velocity.x()), 1e-9);
  const EnergyReport e = sys.energy();
  EXPECT_GT(e.external_work, 0.0);
  EXPECT_LT(std::abs(e.residual), 1e-6 * e.external_work);
}
