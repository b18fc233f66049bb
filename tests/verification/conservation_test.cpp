// Conservation laws of the particle system (docs/design/VERIFICATION.md "Energy"; docs/design/ARCHITECTURE.md).
// - Linear momentum to round-off in particle–particle collisions (equal and opposite pair forces).
// - Angular momentum to round-off in a frictional oblique collision (both tangential forces act at
//   the same contact point; velocity Verlet's drift conserves x × mv exactly).
// - A 1,000-sphere gas, e = 1, μ = 0, ≥ 50 steps per contact, rigid walls: total energy
//   (translational + rotational + contact elastic) within 1e-4 over 1e5 steps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

Material material(double e, double mu, double E = 1e7) {
  return Material{"m", 1000.0, E, 0.3, e, mu, false, -5};
}

Vec3 momentum(const ParticleStore& P) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < P.size(); ++i) p += P.v[i] / P.inv_mass[i];
  return p;
}

Vec3 angular_momentum(const ParticleStore& P) {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < P.size(); ++i)
    l += P.x[i].cross(P.v[i] / P.inv_mass[i]) + P.w[i] / P.inv_inertia[i];
  return l;
}

SphereInit sphere(ParticleId id, Vec3 x, Vec3 v, double r, Vec3 w = Vec3::Zero()) {
  SphereInit s;
  s.id = id;
  s.position = x;
  s.velocity = v;
  s.angular_velocity = w;
  s.radius = r;
  s.mass = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;
  s.inertia = 0.4 * s.mass * r * r;
  return s;
}

}  // namespace

TEST(Conservation, LinearMomentumInCollisions) {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 5e-6;
  s.contact.rolling_friction = 0.1;
  DemSystem sys({material(0.5, 0.4)}, s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), rad(0.008, 0.012);
  int id = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        sys.add_sphere(sphere(id++, Vec3(0.025 * i, 0.025 * j, 0.025 * k), Vec3(u(rng), u(rng), u(rng)),
                              rad(rng), Vec3(10 * u(rng), 10 * u(rng), 10 * u(rng))));
  sys.initialize();
  const Vec3 p0 = momentum(sys.particles());
  double scale = 0;
  for (std::size_t i = 0; i < sys.particles().size(); ++i)
    scale += (sys.particles().v[i] / sys.particles().inv_mass[i]).norm();
  for (int step = 0; step < 20000; ++step) sys.step();
  EXPECT_GT(sys.energy().dissipated, 0.0) << "the spheres must have collided";
  EXPECT_LT((momentum(sys.particles()) - p0).norm(), 1e-12 * scale);
}

TEST(Conservation, AngularMomentumInFrictionalObliqueCollision) {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 2e-6;
  DemSystem sys({material(0.7, 0.5)}, s);
  sys.add_sphere(sphere(0, Vec3(-0.021, 0.004, 0.001), Vec3(1.0, 0.0, 0.0), 0.01, Vec3(0, 0, 30)));
  sys.add_sphere(sphere(1, Vec3(0.021, -0.004, 0.0), Vec3(-1.0, 0.1, 0.0), 0.012, Vec3(5, -20, 0)));
  sys.initialize();
  const Vec3 l0 = angular_momentum(sys.particles());
  const double scale =
      l0.norm() + (sys.particles().x[0].norm() * sys.particles().v[0].norm() / sys.particles().inv_mass[0]);
  bool touched = false;
  for (int step = 0; step < 20000; ++step) {
    sys.step();
    touched = touched || sys.n_contacts() > 0;
  }
  ASSERT_TRUE(touched);
  EXPECT_GT(sys.energy().dissipated, 0.0);
  EXPECT_LT((angular_momentum(sys.particles()) - l0).norm(), 1e-12 * scale);
}

TEST(Conservation, ElasticGasKeepsEnergy) {
  // 1,000 spheres, R = 0.01 m, ρ = 1000, E = 10 MPa, in a cube of side 0.2756 m (packing 0.2),
  // speeds ~1 m/s. Hertz contact time at 3 m/s relative speed 2.9e-4 s; dt = 5e-6 s gives ≥ 55 steps
  // per contact. 1e5 steps = 0.5 s: about 40 collisions per sphere.
  const double r = 0.01, side = std::cbrt(1000 * 4.0 / 3.0 * M_PI * r * r * r / 0.2);
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 5e-6;
  Material m = material(1.0, 0.0);
  Material wall{"wall", 7800, 0, 0, 1.0, 0.0, true, -5};
  DemSystem sys({m, wall}, s);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 1.0 / std::sqrt(3.0));
  int id = 0;
  const double pitch = (side - 2 * r) / 10;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k)
        sys.add_sphere(sphere(id++, Vec3(r + pitch * (i + 0.5), r + pitch * (j + 0.5), r + pitch * (k + 0.5)),
                              Vec3(g(rng), g(rng), g(rng)), r));
  for (int a = 0; a < 3; ++a) {
    sys.add_wall(Wall{Vec3::Zero(), Vec3::Unit(a), 1});
    sys.add_wall(Wall{Vec3::Constant(side), -Vec3::Unit(a), 1});
  }
  sys.initialize();
  auto total = [&]() {
    const EnergyReport e = sys.energy();
    return e.kinetic + e.rotational + e.elastic;
  };
  const double e0 = total();
  double worst = 0;
  std::int64_t contacts_seen = 0;
  for (int step = 1; step <= 100000; ++step) {
    sys.step();
    if (step % 1000 == 0) {
      worst = std::max(worst, std::abs(total() - e0) / e0);
      contacts_seen += sys.n_contacts();
    }
  }
  std::printf(
      "gas: worst relative energy error %.3e over 1e5 steps, %lld rebuilds, contacts per sample %.1f\n",
      worst, (long long)sys.n_rebuilds(), contacts_seen / 100.0);
  EXPECT_GT(contacts_seen, 100);
  EXPECT_LT(worst, 1e-4);
}
