#pragma once
// A rigid cone pressed into an elastic half-space (Sneddon 1965, Int. J. Eng. Sci. 3:47–65, the
// cone of semi-apex angle α): the contact of an angular asperity or a wedge-shaped ice edge, whose
// stiffness grows with the overlap faster than Hertz's:
//   F = (2/π)·E*·tan α·δ²,  a = 2δ·tan α/π,  S_n = dF/dδ = 2E*a,  k_t = 8G*a (Mindlin's ratio for
//   a circular contact), stored energy (2/(3π))·E*·tan α·δ³. R* does not enter.
// Damping c_n = 2γ√(S_n m*) (damping factor 1): with S_n ∝ δ the restitution does not depend on
// the impact speed, as for Hertz with Tsuji's δ^{1/4} damping; γ is mapped from e on the
// dimensionless force x² + 2√2·γ·√x·v (docs/design/PHYSICS.md §1.1, restitution_map.cpp).
#include <array>
#include <cmath>

#include "brash/dem/laws/law_base.h"

namespace brash::dem {

struct ConeLaw {
  static constexpr LawKind kind = LawKind::cone;
  static constexpr std::string_view keyword = "cone";
  static constexpr double damping_factor = 1.0;
  static constexpr std::array<LawParameter, 1> parameters{{
      {"cone_angle", std::numeric_limits<double>::quiet_NaN(), 0.0, true,
       "degrees, the cone's semi-apex angle α (F = (2/π)·E*·tan α·δ², Sneddon 1965)", 90.0, true},
  }};
  static ConeLaw make(const ContactSettings& s) {
    return {std::tan(s.parameter("cone_angle", 45.0) * M_PI / 180.0)};
  }

  double tan_angle = 1.0;  // tan α

  NormalElastic normal(double e_star, double g_star, double /*r_star*/, double delta) const {
    const double a = 2.0 / M_PI * tan_angle * delta;  // contact radius
    NormalElastic out;
    out.force = e_star * a * delta;  // (2/π)·E*·tan α·δ²
    out.normal_stiffness = 2.0 * e_star * a;
    out.tangential_stiffness = 8.0 * g_star * a;
    out.energy = e_star * a * delta * delta / 3.0;
    return out;
  }
  // The overlap at which the elastic force is `force` (the inverse of normal(); the crushing cap).
  double elastic_overlap(double e_star, double /*r_star*/, double force) const {
    return std::sqrt(0.5 * M_PI * force / (e_star * tan_angle));
  }
  // ½m*v² = (2/(3π))·E*·tan α·δ³ at the peak of a head-on impact.
  double impact_overlap(double e_star, double /*r_star*/, double m_star, double v) const {
    return std::cbrt(3.0 * M_PI * m_star * v * v / (4.0 * e_star * tan_angle));
  }
  // Undamped: 2·(δ_max/v)·∫₀¹(1 − u³)^{−1/2}du = 2.80436·δ_max/v (Γ(1/3)Γ(1/2)/(3Γ(5/6)) = 1.40218).
  double contact_time(double e_star, double r_star, double m_star, double v, double /*k_n*/) const {
    return 2.0 * 1.4021821053254548 * impact_overlap(e_star, r_star, m_star, v) / v;
  }
  static double restitution_force(double gamma, double x, double v) {
    const double xp = x > 0.0 ? x : 0.0;
    return xp * xp + 2.0 * std::sqrt(2.0) * gamma * std::sqrt(xp) * v;
  }
  double tangential_damping_scale(double e_star, double g_star) const {
    return std::sqrt(4.0 * g_star / e_star);
  }
};

}  // namespace brash::dem
