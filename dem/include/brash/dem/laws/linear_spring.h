#pragma once
// Linear spring–dashpot (Cundall & Strack 1979, Géotechnique 29:47–65): k_n given, or E*·R*;
// tangential k_t = κ·k_n; damping c_n = 2γ√(k_n m*) (docs/design/PHYSICS.md §1.1).
#include <array>
#include <cmath>

#include "brash/dem/laws/law_base.h"

namespace brash::dem {

struct LinearSpringLaw {
  static constexpr LawKind kind = LawKind::linear;
  static constexpr std::string_view keyword = "linear";
  static constexpr double damping_factor = 1.0;
  static constexpr std::array<LawParameter, 2> parameters{{
      {"linear_stiffness", 0.0, 0.0, false, "N/m; 0 = E*·R*"},
      {"tangential_ratio", 2.0 / 7.0, 0.0, true, "k_t/k_n"},
  }};
  static LinearSpringLaw make(const ContactSettings& s) {
    return {s.parameter("linear_stiffness", parameters[0].fallback),
            s.parameter("tangential_ratio", parameters[1].fallback)};
  }

  double stiffness = 0.0;  // N/m; 0 → E*·R*
  double tangential_ratio = 2.0 / 7.0;

  NormalElastic normal(double e_star, double /*g_star*/, double r_star, double delta) const {
    const double k = stiffness > 0.0 ? stiffness : e_star * r_star;
    NormalElastic out;
    out.force = k * delta;
    out.normal_stiffness = k;
    out.tangential_stiffness = tangential_ratio * k;
    out.energy = 0.5 * k * delta * delta;
    return out;
  }
  // The overlap at which the elastic force is `force` (the inverse of normal(); the crushing cap).
  double elastic_overlap(double e_star, double r_star, double force) const {
    return force / (stiffness > 0.0 ? stiffness : e_star * r_star);
  }
  // The law's stiffness is the same at any overlap: its value at δ = 1 serves the time step.
  double impact_overlap(double, double, double, double) const { return 1.0; }
  double contact_time(double, double, double m_star, double, double k_n) const {
    return M_PI * std::sqrt(m_star / k_n);
  }
  // x + 2γ·v (Schwager & Pöschel 2007, Granular Matter 9:465–469).
  static double restitution_force(double gamma, double x, double v) {
    const double xp = x > 0.0 ? x : 0.0;
    return xp + 2.0 * gamma * v;
  }
  double tangential_damping_scale(double, double) const { return std::sqrt(tangential_ratio); }
};

}  // namespace brash::dem
