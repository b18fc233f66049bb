// The clipped-force restitution mapping (docs/design/PHYSICS.md §1.1).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/restitution_map.h"

using namespace brash::dem;

// Schwager & Pöschel (2007), Granular Matter 9:465, eqs. 22–24: the numerical single-contact problem
// must reproduce the closed form of the clipped linear dashpot on all three damping branches.
TEST(RestitutionMap, LinearMatchesSchwagerPoeschelClosedForm) {
  for (double gamma : {0.0, 0.05, 0.2, 0.5, 0.69, 0.75, 0.95, 1.2, 2.0, 5.0}) {
    EXPECT_NEAR(clipped_restitution(LawKind::linear, gamma), clipped_restitution_linear_closed_form(gamma),
                1e-8)
        << "gamma = " << gamma;
  }
}

// docs/design/PHYSICS.md §1.1: with the textbook γ(e) and clipping, e = 0.3 rebounds at about 0.40.
TEST(RestitutionMap, TextbookDampingOverestimatesReboundWhenClipped) {
  const double e = clipped_restitution(LawKind::linear, textbook_damping_for_restitution(0.3));
  EXPECT_NEAR(e, 0.40, 0.01);
}

TEST(RestitutionMap, InverseRealizesTarget) {
  for (LawKind law : {LawKind::linear, LawKind::hertz}) {
    for (double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) {
      const double g = damping_for_restitution(law, e);
      EXPECT_NEAR(clipped_restitution(law, g), e, 1e-9) << "e = " << e;
    }
  }
  // The mapping is overdamped (γ > 1) below e ≈ 0.1 for the linear law (docs/design/PHYSICS.md §1.1).
  EXPECT_GT(damping_for_restitution(LawKind::linear, 0.05), 1.0);
  EXPECT_LT(damping_for_restitution(LawKind::linear, 0.3), 1.0);
}

TEST(RestitutionMap, HertzWithoutDampingIsElasticAndMonotone) {
  EXPECT_NEAR(clipped_restitution(LawKind::hertz, 0.0), 1.0, 1e-9);
  double prev = 1.0;
  for (double g = 0.1; g < 5.0; g += 0.3) {
    const double e = clipped_restitution(LawKind::hertz, g);
    EXPECT_LT(e, prev);
    prev = e;
  }
}

TEST(RestitutionMap, RejectsOutOfRange) {
  EXPECT_THROW(damping_for_restitution(LawKind::hertz, 0.0), std::invalid_argument);
  EXPECT_THROW(damping_for_restitution(LawKind::hertz, 1.1), std::invalid_argument);
  EXPECT_THROW(damping_for_restitution(LawKind::linear, -0.2), std::invalid_argument);
}
