#pragma once
// Maps a coefficient of restitution e to the damping ratio γ that realizes it when the normal force
// is clipped at zero (docs/design/PHYSICS.md §1.1). The textbook γ = −ln e/√(π²+ln²e) ignores the clipping and
// gives a rebound above e; here γ comes from the dimensionless single-contact problem of each law:
//
//   linear:  ξ'' + 2γ ξ' + ξ = 0                  (closed form: Schwager & Pöschel 2007,
//                                                   Granular Matter 9:465, implemented below)
//   hertz:   ξ'' + √5·γ ξ^{1/4} ξ' + ξ^{3/2} = 0   (no closed form; integrated by RK4)
//
// with ξ(0) = 0, ξ'(0) = 1 and the contact ending where the total force first returns to zero;
// e = −ξ' there. Both problems are independent of impact speed and stiffness.
#include "brash/dem/contact_law.h"

namespace brash::dem {

// Rebound ratio of the clipped dimensionless problem for damping ratio γ ≥ 0 (numerical, both laws).
double clipped_restitution(LawKind law, double gamma);

// Closed form of Schwager & Pöschel (2007) for the clipped linear law, any γ ≥ 0.
double clipped_restitution_linear_closed_form(double gamma);

// γ such that clipped_restitution(law, γ) = e, for e in (0, 1]; e = 1 gives 0.
// Throws std::invalid_argument outside (0, 1] or below what the law can reach. Results are cached.
double damping_for_restitution(LawKind law, double e);

// The textbook mapping without clipping, for comparison in `check` and the docs.
double textbook_damping_for_restitution(double e);

}  // namespace brash::dem
