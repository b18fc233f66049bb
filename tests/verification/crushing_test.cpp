// Local crushing contacts (docs/failure-laws.md "Local crushing"; contact_kernel.h).
// - Quasi-static cycle of a crushing Hertz contact: F = Hertz(δ) up to the yield overlap
//   δ_y = R*(3πp_c/(4E*))², then F = πp_c·R*·δ (Thornton 1997's loading branch, 1e-12), unloading
//   on Hertz(δ − δ_p,max) to zero at δ_p,max (1e-12); the crushing work booked equals the closed
//   form W_load − W_el(δ_e,max) (1e-4 with 10⁵ increments: a right sum of p_c·πR*δ·Δδ_p).
// - Impacts (a sphere on a wall, two spheres head on), undamped and frictionless: the rebound speed
//   follows from the energies alone, e² = W_el(δ_e,max)/(½m*v²) with δ_max from
//   ½m*v² = W_H(δ_y) + ½πp_cR*(δ_max² − δ_y²) (1e-3); the crushing work is ½m*v²(1 − e²) and the
//   energy balance closes (residual below 1e-6 of the impact energy).
// - With the face area A = (2R)² the cap is the constant p_c·A: a quasi-static cycle follows Hertz
//   to f_el(δ_y) = p_c·A, stays there, unloads on Hertz(δ − δ_p) and books p_c·A·(δ_max − δ_y)
//   (1e-9); an impact rebounds with e² = W_H(δ_y)/(½m*v²) (1e-3).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/contact_kernel.h"
#include "brash/dem/dem_system.h"
#include "brash/dem/laws/hertz_mindlin.h"

using namespace brash::dem;

namespace {

constexpr double kE = 1e7, kNu = 0.3, kRho = 1000.0, kR = 0.01, kP = 1e5;

double hertz_energy(double e_star, double r_star, double d) {
  return d > 0.0 ? 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(d, 2.5) : 0.0;
}

// The closed form of an undamped crushing impact at relative speed v: the coefficient of
// restitution and the crushing work (the header).
struct ImpactForm {
  double restitution, crushed;
};
ImpactForm impact_closed_form(double e_star, double r_star, double m_star, double p, double v) {
  const double d_y = r_star * std::pow(3.0 * M_PI * p / (4.0 * e_star), 2.0);
  const double kinetic = 0.5 * m_star * v * v;
  const double w_y = hertz_energy(e_star, r_star, d_y);
  // ½m*v² = W_y + ½πpR*(δ_max² − δ_y²)
  const double d_max = std::sqrt(d_y * d_y + 2.0 * (kinetic - w_y) / (M_PI * p * r_star));
  const double d_e = HertzMindlinLaw{}.elastic_overlap(e_star, r_star, M_PI * p * r_star * d_max);
  const double w_el = hertz_energy(e_star, r_star, d_e);
  return {std::sqrt(w_el / kinetic), kinetic - w_el};
}

PairParams crushing_params(double e_star, double p) {
  PairParams pp;
  pp.e_star = e_star;
  pp.g_star = 0.4 * e_star;
  pp.friction = 0.0;
  pp.gamma = 0.0;
  pp.valid = true;
  pp.crush_pressure = p;
  pp.crush_face = false;  // Thornton's area πR*δ (the face area: its own tests below)
  return pp;
}

SphereInit sphere(ParticleId id, Vec3 x, Vec3 v) {
  SphereInit s;
  s.id = id;
  s.position = x;
  s.velocity = v;
  s.radius = kR;
  s.mass = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
  s.inertia = 0.4 * s.mass * kR * kR;
  return s;
}

Material crushing_material(bool face = false, double p = kP) {
  Material m{"m", kRho, kE, kNu, 1.0, 0.0, false, -5};
  m.crushing_pressure = p;
  m.crushing_face = face;
  return m;
}

// No gravity, a step of 1 µs (t_c/1000 and finer), a skin of 2 mm.
DemSettings impact_settings() {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 1e-6;
  s.skin = 0.002;
  return s;
}

// Steps until the contact is over; returns the system for its state and energy.
void run_impact(DemSystem& sys) {
  sys.initialize();
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    sys.step();
    const bool now = sys.n_contacts() > 0;
    if (touched && !now) return;
    touched = touched || now;
  }
  FAIL() << "the contact did not end";
}

}  // namespace

TEST(LocalCrushing, QuasiStaticCycleFollowsThorntonsLoadingAndElasticUnloading) {
  const double e_star = 1e9, r_star = 0.05, p = 2e6;
  const PairParams pp = crushing_params(e_star, p);
  const HertzMindlinLaw law;
  const double d_y = r_star * std::pow(3.0 * M_PI * p / (4.0 * e_star), 2.0);
  const double d_max = 20.0 * d_y;
  const int n = 100000;
  ContactHistory h;
  double crushed = 0.0, plastic_max = 0.0;
  const ContactKinematics still{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const ContactBody body{1.0, r_star, 0.0};
  auto at = [&](double d) {
    const ContactGeometry g{Vec3::UnitX(), d, 0.05, 0.05};
    ContactResult r;
    contact_force(law, pp, g, still, body, 1e-6, h, r);
    crushed += r.crushed;
    EXPECT_EQ(r.dissipated, r.crushed) << "no relative motion: only crushing dissipates";
    return r.normal_force;
  };
  for (int k = 1; k <= n; ++k) {
    const double d = d_max * k / n;
    const double f = at(d);
    if (d < 0.999 * d_y) {
      EXPECT_NEAR(f, 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5), 1e-12 * f) << d;
    } else if (d > 1.001 * d_y) {
      EXPECT_NEAR(f, M_PI * p * r_star * d, 1e-12 * f) << d;
    }
  }
  plastic_max = h.plastic;
  EXPECT_NEAR(plastic_max, d_max - law.elastic_overlap(e_star, r_star, M_PI * p * r_star * d_max), 1e-15);
  for (int k = n - 1; k >= 0; --k) {
    const double d = d_max * k / n;
    const double f = at(d);
    const double de = d - plastic_max;
    EXPECT_NEAR(f, de > 0.0 ? 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(de, 1.5) : 0.0,
                1e-12 * M_PI * p * r_star * d_max)
        << d;
  }
  EXPECT_EQ(h.plastic, plastic_max) << "unloading is elastic";
  const double w_load =
      hertz_energy(e_star, r_star, d_y) + 0.5 * M_PI * p * r_star * (d_max * d_max - d_y * d_y);
  const double w_el = hertz_energy(e_star, r_star, d_max - plastic_max);
  EXPECT_NEAR(crushed, w_load - w_el, 1e-4 * (w_load - w_el));
}

TEST(LocalCrushing, AnOpenedContactReleasesItsTangentialSpring) {
  // Crushed, then opened (δ < δ_p) while the spheres slide 0.1 m past each other, then closed
  // again: the slide stores nothing (k_t = 0 while open), so the reload books no more than its work.
  const double e_star = 1e9, r_star = 0.05, p = 2e6, dt = 1e-4;
  PairParams pp = crushing_params(e_star, p);
  pp.friction = 0.5;
  const HertzMindlinLaw law;
  const ContactBody body{1.0, r_star, 0.0};
  ContactHistory h;
  auto at = [&](double d, double v_t) {
    ContactResult r;
    contact_force(law, pp, ContactGeometry{Vec3::UnitX(), d, 0.05, 0.05},
                  ContactKinematics{Vec3(0.0, v_t, 0.0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, body, dt,
                  h, r);
    return r;
  };
  const double d_max = 1e-3;
  for (int k = 1; k <= 100; ++k) at(d_max * k / 100, 0.0);
  const double dp = h.plastic;
  ASSERT_GT(dp, 0.5 * d_max);
  for (int k = 0; k < 1000; ++k) at(0.9 * dp, 1.0);
  EXPECT_EQ(h.xi.norm(), 0.0) << "no tangential spring while open";
  const ContactResult r = at(d_max, 1.0);
  EXPECT_LT(r.dissipated,
            (r.normal_force * 0.5 + r.normal_force) * 1.0 * dt + p * M_PI * r_star * d_max * (d_max - dp))
      << "the reload dissipates at most its slip and crushing work";
}

TEST(LocalCrushing, AFreshContactYieldsWithoutBookingWork) {
  // A pair released by a bond at a large overlap: the first step puts it on the cap, no work.
  const double e_star = 1e9, r_star = 0.05, p = 2e6, d = 0.01;
  const PairParams pp = crushing_params(e_star, p);
  ContactHistory h;
  ContactResult r;
  contact_force(HertzMindlinLaw{}, pp, ContactGeometry{Vec3::UnitX(), d, 0.05, 0.05},
                ContactKinematics{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()},
                ContactBody{1.0, r_star, 0.0}, 1e-6, h, r);
  EXPECT_NEAR(r.normal_force, M_PI * p * r_star * d, 1e-12 * r.normal_force);
  EXPECT_EQ(r.crushed, 0.0);
  EXPECT_GT(h.plastic, 0.9 * d);
}

TEST(LocalCrushing, SphereOnAWallReboundsAsTheEnergiesGive) {
  const DemSettings s = impact_settings();
  const double v = 0.5;
  DemSystem sys({crushing_material()}, s);
  sys.add_sphere(sphere(0, Vec3(kR + 1e-4, 0.0, 0.0), Vec3(-v, 0.0, 0.0)));
  sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitX(), 0});
  run_impact(sys);
  const double e_star = 1.0 / (2.0 * (1.0 - kNu * kNu) / kE), m = kRho * 4.0 / 3.0 * M_PI * std::pow(kR, 3);
  const ImpactForm form = impact_closed_form(e_star, kR, m, kP, v);
  ASSERT_LT(form.restitution, 0.6) << "the impact is well into the plastic range";
  EXPECT_NEAR(sys.particles().v[0].x() / v, form.restitution, 1e-3);
  const EnergyReport e = sys.energy();
  EXPECT_NEAR(e.crushing, form.crushed, 1e-3 * form.crushed);
  EXPECT_NEAR(e.dissipated, e.crushing, 1e-9 * e.crushing) << "no damping, no friction";
  EXPECT_LT(std::abs(e.residual), 1e-6 * 0.5 * m * v * v);
}

TEST(LocalCrushing, TwoSpheresHeadOnReboundAsTheEnergiesGive) {
  const DemSettings s = impact_settings();
  const double v = 0.5;  // each, towards the other
  DemSystem sys({crushing_material()}, s);
  sys.add_sphere(sphere(0, Vec3(-kR - 5e-5, 0.0, 0.0), Vec3(v, 0.0, 0.0)));
  sys.add_sphere(sphere(1, Vec3(kR + 5e-5, 0.0, 0.0), Vec3(-v, 0.0, 0.0)));
  run_impact(sys);
  const double e_star = 1.0 / (2.0 * (1.0 - kNu * kNu) / kE), m = kRho * 4.0 / 3.0 * M_PI * std::pow(kR, 3);
  const ImpactForm form = impact_closed_form(e_star, 0.5 * kR, 0.5 * m, kP, 2.0 * v);
  ASSERT_LT(form.restitution, 0.6);
  const double v_rel = sys.particles().v[1].x() - sys.particles().v[0].x();
  EXPECT_NEAR(v_rel / (2.0 * v), form.restitution, 1e-3);
  const EnergyReport e = sys.energy();
  EXPECT_NEAR(e.crushing, form.crushed, 1e-3 * form.crushed);
  EXPECT_LT(std::abs(e.residual), 1e-6 * m * v * v);
}

TEST(LocalCrushing, FaceAreaCapsTheForceAtPressureTimesTheCellFace) {
  const double e_star = 1e9, r_star = 0.05, p = 2e6, area = 4.0 * 0.1 * 0.1;
  PairParams pp = crushing_params(e_star, p);
  pp.crush_face = true;
  const HertzMindlinLaw law;
  const double cap = p * area, d_y = law.elastic_overlap(e_star, r_star, cap), d_max = 10.0 * d_y;
  ContactHistory h;
  double crushed = 0.0;
  const ContactKinematics still{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const ContactBody body{1.0, r_star, 0.0, area};
  auto at = [&](double d) {
    ContactResult r;
    contact_force(law, pp, ContactGeometry{Vec3::UnitX(), d, 0.1, 0.1}, still, body, 1e-6, h, r);
    crushed += r.crushed;
    return r.normal_force;
  };
  const int n = 10000;
  for (int k = 1; k <= n; ++k) {
    const double d = d_max * k / n, f = at(d);
    EXPECT_NEAR(f, std::min(cap, 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5)), 1e-12 * cap)
        << d;
  }
  EXPECT_NEAR(h.plastic, d_max - d_y, 1e-15);
  EXPECT_NEAR(crushed, cap * (d_max - d_y), 1e-9 * cap * d_max);
  for (int k = n - 1; k >= 0; --k) {
    const double d = d_max * k / n, de = d - (d_max - d_y), f = at(d);
    EXPECT_NEAR(f, de > 0.0 ? 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(de, 1.5) : 0.0, 1e-12 * cap);
  }
}

TEST(LocalCrushing, FaceAreaImpactReboundsAsTheEnergiesGive) {
  const DemSettings s = impact_settings();
  const double v = 0.5;
  const double p = 1250.0;  // a cap of 0.5 N: about a tenth of the impact energy stays elastic
  DemSystem sys({crushing_material(true, p)}, s);
  sys.add_sphere(sphere(0, Vec3(kR + 1e-4, 0.0, 0.0), Vec3(-v, 0.0, 0.0)));
  sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitX(), 0});
  run_impact(sys);
  const double e_star = 1.0 / (2.0 * (1.0 - kNu * kNu) / kE), m = kRho * 4.0 / 3.0 * M_PI * std::pow(kR, 3);
  const double cap = p * 4.0 * kR * kR, d_y = HertzMindlinLaw{}.elastic_overlap(e_star, kR, cap);
  const double kinetic = 0.5 * m * v * v, w_y = hertz_energy(e_star, kR, d_y);
  ASSERT_LT(w_y, 0.3 * kinetic) << "the impact is well into the plastic range";
  EXPECT_NEAR(sys.particles().v[0].x() / v, std::sqrt(w_y / kinetic), 1e-3);
  const EnergyReport e = sys.energy();
  EXPECT_NEAR(e.crushing, kinetic - w_y, 1e-3 * kinetic);
  EXPECT_LT(std::abs(e.residual), 1e-6 * kinetic);
}

// A plastic bond crushed through by two heavy spheres closing at 2 m/s: it yields, breaks at its
// plastic shortening, and the pair it releases goes on as a crushing contact that starts free of
// stress at the bond's overlap (DemSystem::released_overlap), crushes further and rebounds. The
// energy balance closes to 1e-3 of the impact energy (2.8e-4 here); a contact that started on the crushing cap
// would create its elastic energy (7.8 J here, 3 % of the 262 J).
TEST(LocalCrushing, APairReleasedByACrushedBondStartsFreeOfStress) {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 1e-5;
  s.skin = 0.01;
  Material m{"m", 1e6, 1e9, kNu, 1.0, 0.0, false, -5};
  m.crushing_pressure = 1e6;
  DemSystem sys({m}, s);
  const double r = 0.05, mass = 1e6 * 4.0 / 3.0 * M_PI * r * r * r;
  for (int k = 0; k < 2; ++k) {
    SphereInit si;
    si.id = k;
    si.position = Vec3((2 * k - 1) * r, 0.0, 0.0);
    si.velocity = Vec3(1.0 - 2.0 * k, 0.0, 0.0);
    si.radius = r;
    si.mass = mass;
    si.inertia = 0.4 * mass * r * r;
    sys.add_sphere(si);
  }
  BondParams bp;
  bp.youngs_modulus = 1e9;
  bp.shear_modulus = 4e8;
  bp.damping_ratio = 0.0;
  bp.compressive_strength = 2e6;
  bp.plastic_shortening = 0.05;
  sys.add_bond({0, 1, sys.add_bond_params(bp)});
  sys.initialize();
  const double kinetic = 0.5 * 0.5 * mass * 4.0;
  bool broke = false;
  for (int k = 0; k < 100000; ++k) {
    sys.step();
    broke = broke || sys.n_bonds_broken() > 0;
    if (broke && sys.particles().v[1].x() - sys.particles().v[0].x() > 0.0 && sys.n_contacts() == 0) break;
  }
  ASSERT_TRUE(broke) << "the bond was crushed through";
  const EnergyReport e = sys.energy();
  EXPECT_GT(e.crushing, 0.5 * kinetic) << "the bond's plastic work and the contact's crushing";
  EXPECT_LT(std::abs(e.residual), 1e-3 * kinetic);
}
