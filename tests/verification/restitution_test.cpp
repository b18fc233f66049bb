// Realized restitution of a normal impact through the stepping code path (docs/design/PHYSICS.md §1.1): for
// e = 0.05 … 1.0 and both laws, within 0.5 % of e at dt ≤ t_c/1000. Ice-like spheres (R = 0.1 m,
// E = 1 GPa, ν = 0.33, ρ = 910) head on at 0.5 m/s, and the same sphere on a rigid wall.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/dem_system.h"
#include "brash/dem/restitution_probe.h"

using namespace brash::dem;

namespace {

std::vector<Material> materials(double e) {
  Material ice{"ice", 910.0, 1e9, 0.33, e, 0.0, false, -5.0};
  Material wall{"wall", 7800.0, 0.0, 0.0, e, 0.0, true, -5.0};
  return {ice, wall};
}

// Undamped contact time of the pair (Hertz: 2.9432 δmax/v; linear: π√(m*/k)).
double contact_time(LawKind law, bool wall, double r, double v) {
  const double m = 910.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const double m_star = wall ? m : 0.5 * m, r_star = wall ? r : 0.5 * r;
  const double e_star = 1.0 / ((wall ? 1.0 : 2.0) * (1.0 - 0.33 * 0.33) / 1e9);
  if (law == LawKind::linear) return M_PI * std::sqrt(m_star / (e_star * r_star));
  const double d = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  return 2.9432 * d / v;
}

}  // namespace

class Restitution : public ::testing::TestWithParam<std::tuple<LawKind, double, bool>> {};

TEST_P(Restitution, ReboundRatioEqualsTargetAtFineStep) {
  const auto [law, e, wall] = GetParam();
  ContactSettings contact;
  contact.law = law;
  const double r = 0.1, v = 0.5;
  const double dt = contact_time(law, wall, r, v) / 1000.0;
  const ImpactProbe p = probe_impact(materials(e), contact, {}, 0, wall ? 1 : 0, wall, r, v, dt);
  EXPECT_NEAR(p.restitution, e, 0.005 * e) << "law " << int(law) << " e " << e << " wall " << wall;
  EXPECT_GT(p.steps_in_contact, 300);
}

INSTANTIATE_TEST_SUITE_P(AllTargets, Restitution,
                         ::testing::Combine(::testing::Values(LawKind::hertz, LawKind::linear),
                                            ::testing::Values(0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0),
                                            ::testing::Values(false, true)));

// The error at the default dt (safety 0.2 of dt_crit, at most t_c/20) is what `check` prints; here it
// is measured and bounded, so a regression in the mapping or the integrator shows.
TEST(Restitution, ErrorAtDefaultStepIsMeasuredAndSmall) {
  for (LawKind law : {LawKind::hertz, LawKind::linear}) {
    for (double e : {0.1, 0.3, 0.7}) {
      ContactSettings contact;
      contact.law = law;
      const double r = 0.1, v = 0.5;
      const double dt = contact_time(law, false, r, v) / 20.0;
      const ImpactProbe p = probe_impact(materials(e), contact, {}, 0, 0, false, r, v, dt);
      std::printf("law %s e = %.2f: realized %.4f at dt = t_c/20 (error %+.2f %%)\n",
                  law == LawKind::hertz ? "hertz" : "linear", e, p.restitution,
                  100 * (p.restitution / e - 1));
      EXPECT_NEAR(p.restitution, e, 0.1 * e);
    }
  }
}
