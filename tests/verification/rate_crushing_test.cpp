// Rate-dependent crushing of structure contacts (docs/failure-laws.md "Rate-dependent crushing";
// contact_kernel.h "Rate"). A contact closed at a constant rate c against a rigid skin, undamped:
// - Ductile (c < v_t): the power-law creep δ̇_p = v_t·(F/F_d)^n reaches the steady force
//   F = F_d·(c/v_t)^(1/n) (closed form; 2e-3 after 15 s, over 20 relaxation times), and every joule
//   put in then goes to creep: the crushing work over a steady stretch is F·c·Δt (2e-4).
// - Brittle (c > v_t): the force peaks within one step's increment below F_d = p_d·A, drops at
//   once to F_b = p_c·A, releasing the elastic energy between the two (Hertz: W = 2/5·F·δ_e;
//   1e-9), and stays at F_b (1e-12) with crushing work F_b·c·Δt.
// - Back to ductile: after brittle failure, closure slower than the creep at F_b (c < v_t·(F_b/F_d)^n)
//   returns the contact to creep and to its steady F_d·(c/v_t)^(1/n); closure faster than that stays
//   brittle at F_b (the hysteresis of the law).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/contact_kernel.h"
#include "brash/dem/laws/hertz_mindlin.h"

using namespace brash::dem;

namespace {

constexpr double kEStar = 1e9, kR = 0.05, kArea = 4.0 * kR * kR;
constexpr double kBrittle = 2.73e6, kDuctile = 5.46e6, kTransition = 0.006, kN = 3.0, kDt = 1e-4;

PairParams rate_params() {
  PairParams pp;
  pp.e_star = kEStar;
  pp.g_star = 0.4 * kEStar;
  pp.friction = 0.0;
  pp.gamma = 0.0;
  pp.valid = true;
  pp.crush_pressure = kBrittle;
  pp.crush_face = true;
  pp.ductile_pressure = kDuctile;
  pp.creep_speed = kTransition;
  pp.creep_exponent = kN;
  return pp;
}

// A contact against a rigid skin whose overlap grows at a rate set per stretch.
struct Closing {
  const PairParams pp = rate_params();
  const HertzMindlinLaw law{};
  ContactHistory h;
  ContactBody body{1.0, kR, 0.0, kArea, 1.0};  // δ_p,max = 1 m: never reached here
  double overlap = 0.0, force = 0.0, peak = 0.0, crushed = 0.0, elastic = 0.0;
  void run(double rate, double seconds) {
    const ContactKinematics still{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    const int steps = int(std::lround(seconds / kDt));
    for (int s = 0; s < steps; ++s) {
      overlap += rate * kDt;
      ContactResult r;
      contact_force(law, pp, ContactGeometry{Vec3::UnitX(), overlap, kR, 0.0}, still, body, kDt, h, r);
      force = r.normal_force;
      peak = std::max(peak, force);
      crushed += r.crushed;
      elastic = r.elastic_energy;
    }
  }
};

double steady(double rate) { return kDuctile * kArea * std::pow(rate / kTransition, 1.0 / kN); }
double hertz_overlap(double f) { return std::pow(f / (4.0 / 3.0 * kEStar * std::sqrt(kR)), 2.0 / 3.0); }

}  // namespace

TEST(RateCrushing, DuctileCreepReachesTheSteadyForceOfThePowerLaw) {
  for (double ratio : {0.5, 0.25, 0.125}) {
    Closing c;
    const double rate = ratio * kTransition;
    // Loading to the steady elastic overlap takes δ_e/c ≤ 2.7 s, the relaxation time
    // δ_e/(1.5·n·v_t·(F/F_d)^n) ≤ 0.6 s at these rates.
    c.run(rate, 15.0);
    EXPECT_NEAR(c.force, steady(rate), 2e-3 * steady(rate)) << ratio;
    EXPECT_FALSE(c.h.brittle) << ratio;
    EXPECT_LT(c.peak, kDuctile * kArea) << "no brittle failure below the transition";
    const double before = c.crushed;
    c.run(rate, 1.0);
    EXPECT_NEAR(c.crushed - before, c.force * rate * 1.0, 2e-4 * c.force * rate)
        << "steady: all work is creep";
  }
}

TEST(RateCrushing, BrittleAboveTheTransitionDropsToTheBrittleCap) {
  Closing c;
  const double rate = 2.0 * kTransition;
  const double f_d = kDuctile * kArea, f_b = kBrittle * kArea;
  double crushed_before = 0.0;
  // Step up to the failure: the force stays below F_d and reaches it within one increment.
  while (!c.h.brittle) {
    crushed_before = c.crushed;
    c.run(rate, kDt);
    ASSERT_LT(c.overlap, 0.1) << "no failure";
  }
  const double k_max = 2.0 * kEStar * std::sqrt(kR * hertz_overlap(f_d));  // dF/dδ at F_d
  EXPECT_LE(c.peak, f_d);
  EXPECT_GT(c.peak, f_d - 1.01 * k_max * rate * kDt) << "the peak is F_d within one increment";
  EXPECT_NEAR(c.force, f_b, 1e-12 * f_b);
  // The drop releases W(F_d) − W(F_b), W = 2/5·F·δ_e, within the step's increment past F_d.
  const double drop = 0.4 * (f_d * hertz_overlap(f_d) - f_b * hertz_overlap(f_b));
  EXPECT_NEAR(c.crushed - crushed_before, drop, 2e-3 * drop);
  EXPECT_NEAR(c.elastic, 0.4 * f_b * hertz_overlap(f_b), 1e-9 * c.elastic);
  const double before = c.crushed;
  c.run(rate, 1.0);
  EXPECT_TRUE(c.h.brittle);
  EXPECT_NEAR(c.force, f_b, 1e-12 * f_b);
  EXPECT_NEAR(c.crushed - before, f_b * rate * 1.0, 1e-9 * f_b * rate);
}

TEST(RateCrushing, SlowClosureAfterFailureCreepsAgainAndFasterStaysBrittle) {
  const double f_b = kBrittle * kArea;
  const double creep_at_cap = kTransition * std::pow(kBrittle / kDuctile, kN);  // v_t/8
  {
    Closing c;
    c.run(2.0 * kTransition, 1.0);
    ASSERT_TRUE(c.h.brittle);
    c.run(0.5 * creep_at_cap, 6.0);
    EXPECT_FALSE(c.h.brittle) << "below its cap the failed zone creeps again";
    const double f = steady(0.5 * creep_at_cap);
    EXPECT_NEAR(c.force, f, 2e-3 * f);
    EXPECT_LT(c.force, f_b);
    // and it fails again when the closure rises past the transition
    c.run(2.0 * kTransition, 1.0);
    EXPECT_TRUE(c.h.brittle);
    EXPECT_NEAR(c.force, f_b, 1e-12 * f_b);
  }
  {
    Closing c;
    c.run(2.0 * kTransition, 1.0);
    c.run(0.5 * kTransition, 3.0);  // faster than the creep at the cap: still crushing at F_b
    EXPECT_TRUE(c.h.brittle);
    EXPECT_NEAR(c.force, f_b, 1e-12 * f_b);
    EXPECT_LT(c.force, steady(0.5 * kTransition)) << "the hysteresis: below the ductile branch";
  }
}
