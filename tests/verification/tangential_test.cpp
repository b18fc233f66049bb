// Tangential law against the closed forms of a sphere on a rigid plane (docs/design/VERIFICATION.md):
// - on an incline with tan θ ≤ 7μ/2 the sphere rolls, accelerating at (5/7)·g·sin θ;
//   on a steeper one it slides at g·(sin θ − μ cos θ) while its spin grows at (5/2)·μ·g·cos θ/R;
// - launched sliding at v₀ with no spin on a flat plane it ends rolling at (5/7)·v₀ after
//   2v₀/(7μg), whatever the contact stiffness. Tolerance 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

constexpr double kG = 9.81, kR = 0.05, kRho = 1000.0, kE = 1e8, kNu = 0.3;

struct PlaneCase {
  std::unique_ptr<DemSystem> sys;
  Vec3 down_slope;
};

PlaneCase sphere_on_plane(double theta, double mu, LawKind law, Vec3 v0 = Vec3::Zero()) {
  Material ball{"ball", kRho, kE, kNu, 0.5, mu, false, -5};
  Material plane{"plane", 7800, 0, 0, 0.5, mu, true, -5};
  DemSettings s;
  s.contact.law = law;
  s.gravity = Vec3(0, 0, -kG);
  s.dt = 1e-5;
  PlaneCase out;
  out.sys = std::make_unique<DemSystem>(std::vector<Material>{ball, plane}, s);
  const Vec3 n(std::sin(theta), 0.0, std::cos(theta));
  out.down_slope = Vec3(std::cos(theta), 0.0, -std::sin(theta));
  const double m = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
  // Start at the static overlap so the normal force is steady from the start.
  const double e_star = kE / (1 - kNu * kNu);
  const double fn = m * kG * std::cos(theta);
  const double delta =
      law == LawKind::hertz ? std::pow(3 * fn / (4 * e_star * std::sqrt(kR)), 2.0 / 3.0) : fn / (e_star * kR);
  SphereInit p;
  p.id = 0;
  p.position = (kR - delta) * n;
  p.velocity = v0;
  p.radius = kR;
  p.mass = m;
  p.inertia = 0.4 * m * kR * kR;
  p.material = 0;
  out.sys->add_sphere(p);
  out.sys->add_wall(Wall{Vec3::Zero(), n, 1});
  out.sys->initialize();
  return out;
}

// Mean acceleration along the slope between t1 and t2.
double slope_acceleration(PlaneCase& s, double t1, double t2, double* spin_rate = nullptr) {
  DemSystem& sys = *s.sys;
  double v1 = 0, w1 = 0;
  while (sys.time() < t1 - 1e-12) sys.step();
  v1 = sys.particles().v[0].dot(s.down_slope);
  w1 = sys.particles().w[0].y();
  const double ta = sys.time();
  while (sys.time() < t2 - 1e-12) sys.step();
  const double tb = sys.time();
  if (spin_rate) *spin_rate = (sys.particles().w[0].y() - w1) / (tb - ta);
  return (sys.particles().v[0].dot(s.down_slope) - v1) / (tb - ta);
}

}  // namespace

class Incline : public ::testing::TestWithParam<LawKind> {};

TEST_P(Incline, RollsBelowTheLimitAngle) {
  const double mu = 0.3, theta = 20.0 * M_PI / 180.0;  // tan 20° = 0.36 < 7μ/2 = 1.05
  PlaneCase s = sphere_on_plane(theta, mu, GetParam());
  const double a = slope_acceleration(s, 0.05, 0.5);
  EXPECT_NEAR(a, 5.0 / 7.0 * kG * std::sin(theta), 0.01 * 5.0 / 7.0 * kG * std::sin(theta));
}

TEST_P(Incline, SlidesAboveTheLimitAngle) {
  const double mu = 0.2, theta = 50.0 * M_PI / 180.0;  // tan 50° = 1.19 > 7μ/2 = 0.7
  PlaneCase s = sphere_on_plane(theta, mu, GetParam());
  double spin = 0;
  const double a = slope_acceleration(s, 0.05, 0.3, &spin);
  const double a_ref = kG * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(a, a_ref, 0.01 * a_ref);
  const double spin_ref = 2.5 * mu * kG * std::cos(theta) / kR;
  EXPECT_NEAR(spin, spin_ref, 0.01 * spin_ref);
}

TEST_P(Incline, SlidingSphereEndsRollingAtFiveSevenths) {
  const double mu = 0.3, v0 = 1.0;
  PlaneCase s = sphere_on_plane(0.0, mu, GetParam(), Vec3(v0, 0, 0));
  DemSystem& sys = *s.sys;
  const double t_roll = 2 * v0 / (7 * mu * kG);
  double t_stick = -1;
  while (sys.time() < 3 * t_roll) {
    sys.step();
    const double slip = sys.particles().v[0].x() - kR * sys.particles().w[0].y();
    if (t_stick < 0 && slip < 1e-3 * v0) t_stick = sys.time();
  }
  EXPECT_NEAR(sys.particles().v[0].x(), 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(t_stick, t_roll, 0.01 * t_roll);
}

INSTANTIATE_TEST_SUITE_P(Laws, Incline, ::testing::Values(LawKind::hertz, LawKind::linear),
                         [](const auto& pinfo) {
                           return pinfo.param == LawKind::hertz ? "hertz" : "linear";
                         });
