// The cone contact law (Sneddon 1965; dem/include/brash/dem/laws/cone.h) against its closed forms:
// two spheres meeting head-on at relative speed v. Without damping the peak overlap is
// δ_max = (3π·m*·v²/(4·E*·tan α))^{1/3} and the contact lasts 2.80436·δ_max/v; the kinetic energy
// comes back whole. With damping the rebound speed is e·v, the e the mapping was asked for, at any
// impact speed (the law's damping ∝ √S_n makes e independent of v). Tolerances: 0.5 % on δ_max and
// the duration (steps of t_c/2000), 1e-6 on the undamped energy, 0.5 % on e.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

constexpr double kR = 0.05, kRho = 910.0, kE = 1e8, kNu = 0.3, kAngle = 60.0;

struct Impact {
  double max_overlap = 0.0, duration = 0.0, rebound_speed = 0.0, energy_ratio = 0.0;
};

double closed_form_overlap(double v) {
  const double m = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR, m_star = 0.5 * m;
  const double e_star = kE / (2.0 * (1.0 - kNu * kNu));
  return std::cbrt(3.0 * M_PI * m_star * v * v / (4.0 * e_star * std::tan(kAngle * M_PI / 180.0)));
}

Impact impact(double v, double restitution) {
  Material ice{"ice", kRho, kE, kNu, restitution, 0.0, false, -5};
  DemSettings s;
  s.contact.law = LawKind::cone;
  s.contact.parameters["cone_angle"] = kAngle;
  s.gravity = Vec3::Zero();
  s.dt = 2.80436 * closed_form_overlap(v) / v / 2000.0;
  DemSystem sys(std::vector<Material>{ice}, s);
  const double m = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
  for (int k = 0; k < 2; ++k) {
    SphereInit p;
    p.id = k;
    p.position = Vec3((k ? 1.0 : -1.0) * (kR + 0.1 * closed_form_overlap(v)), 0.0, 0.0);
    p.velocity = Vec3((k ? -0.5 : 0.5) * v, 0.0, 0.0);
    p.radius = kR;
    p.mass = m;
    p.inertia = 0.4 * m * kR * kR;
    p.material = 0;
    sys.add_sphere(p);
  }
  sys.initialize();
  Impact out;
  double t_in = -1.0;
  const double e0 = sys.energy().kinetic;
  for (int step = 0; step < 100000; ++step) {
    sys.step();
    const auto& P = sys.particles();
    const double overlap = 2.0 * kR - (P.x[1] - P.x[0]).norm();
    if (overlap > 0.0 && t_in < 0.0) t_in = sys.time();
    out.max_overlap = std::max(out.max_overlap, overlap);
    if (t_in >= 0.0 && overlap <= 0.0) {
      out.duration = sys.time() - t_in;
      out.rebound_speed = (P.v[1] - P.v[0]).norm();
      out.energy_ratio = sys.energy().kinetic / e0;
      break;
    }
  }
  return out;
}

}  // namespace

TEST(ConeLaw, UndampedImpactMatchesSneddonsClosedForm) {
  for (double v : {0.2, 1.0}) {
    const Impact r = impact(v, 1.0);
    const double dmax = closed_form_overlap(v);
    EXPECT_NEAR(r.max_overlap / dmax, 1.0, 5e-3) << "v = " << v;
    EXPECT_NEAR(r.duration / (2.80436 * dmax / v), 1.0, 5e-3) << "v = " << v;
    EXPECT_NEAR(r.energy_ratio, 1.0, 1e-6) << "v = " << v;
  }
}

TEST(ConeLaw, DampedImpactRealizesTheRestitutionAtAnySpeed) {
  for (double e : {0.3, 0.7})
    for (double v : {0.2, 1.0}) {
      const Impact r = impact(v, e);
      EXPECT_NEAR(r.rebound_speed / v, e, 5e-3 * e) << "e = " << e << ", v = " << v;
    }
}
