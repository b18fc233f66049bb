#pragma once
// Hertz (1882) normal force with Mindlin (1949) tangential stiffness, damping after Tsuji, Tanaka
// & Ishida (1992, Powder Technol. 71:239) with the √(5/6) factor (docs/design/PHYSICS.md §1.1):
//   F = 4/3·E*·√R*·δ^{3/2},  S_n = 2E*a,  k_t = 8G*a,  a = √(R*δ).
#include <array>
#include <cmath>

#include "brash/dem/laws/law_base.h"

namespace brash::dem {

struct HertzMindlinLaw {
  static constexpr LawKind kind = LawKind::hertz;
  static constexpr std::string_view keyword = "hertz";
  static constexpr double damping_factor = 0.91287092917527685;  // √(5/6): c_n = 2γ√(5/6)√(S_n m*)
  static constexpr std::array<LawParameter, 0> parameters{};
  static HertzMindlinLaw make(const ContactSettings&) { return {}; }

  NormalElastic normal(double e_star, double g_star, double r_star, double delta) const {
    const double a = std::sqrt(r_star * delta);  // contact radius
    NormalElastic out;
    out.force = (4.0 / 3.0) * e_star * a * delta;
    out.normal_stiffness = 2.0 * e_star * a;
    out.tangential_stiffness = 8.0 * g_star * a;
    out.energy = (8.0 / 15.0) * e_star * a * delta * delta;
    return out;
  }
  // The overlap at which the elastic force is `force` (the inverse of normal(); the crushing cap).
  double elastic_overlap(double e_star, double r_star, double force) const {
    const double x = 0.75 * force / (e_star * std::sqrt(r_star));
    return std::cbrt(x * x);
  }
  // The overlap at the peak of a head-on impact at relative speed v (docs/design/PHYSICS.md §1.4).
  double impact_overlap(double e_star, double r_star, double m_star, double v) const {
    return std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  }
  // The duration of that impact without damping, 2.87·(m*²/(R*E*²v))^{1/5}.
  double contact_time(double e_star, double r_star, double m_star, double v, double /*k_n*/) const {
    return 2.87 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
  }
  // The dimensionless force of the restitution mapping (docs/design/PHYSICS.md §1.1) at overlap x
  // and overlap rate v: x^{3/2} + √5·γ·x^{1/4}·v.
  static double restitution_force(double gamma, double x, double v) {
    const double xp = x > 0.0 ? x : 0.0;
    return xp * std::sqrt(xp) + std::sqrt(5.0) * gamma * std::sqrt(std::sqrt(xp)) * v;
  }
  // √(k_t/S_n) for the tangential dashpot.
  double tangential_damping_scale(double e_star, double g_star) const {
    return std::sqrt(4.0 * g_star / e_star);
  }
};

}  // namespace brash::dem
