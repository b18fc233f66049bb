#pragma once
// Normal/tangential elastic laws of the spring–damper–slider contact (docs/design/PHYSICS.md §1.1).
//
//   hertz  : Hertz (1882) normal force with Mindlin (1949) tangential stiffness, damping after
//            Tsuji, Tanaka & Ishida (1992) with the √(5/6) factor; F = 4/3·E*·√R*·δ^{3/2}.
//   linear : linear spring k_n (given, or E*·R*), tangential k_t = κ·k_n.
//
// Each law is a small value type with pure member functions; the contact kernel is a template over
// the law, so the inner loop has no virtual call (docs/design/ARCHITECTURE.md "Extension points").
#include <cmath>
#include <string_view>

namespace brash::dem {

enum class LawKind { hertz, linear };

// Elastic state of one normal contact: the elastic force, the normal stiffness S_n used by the
// damper and the time step, the tangential stiffness, and the stored normal elastic energy.
struct NormalElastic {
  double force = 0.0;
  double normal_stiffness = 0.0;
  double tangential_stiffness = 0.0;
  double energy = 0.0;
};

struct HertzMindlinLaw {
  static constexpr LawKind kind = LawKind::hertz;
  static constexpr std::string_view keyword = "hertz";
  // c_n = 2·γ·√(5/6)·√(S_n m*) (docs/design/PHYSICS.md §1.1).
  static constexpr double damping_factor = 0.91287092917527685;  // √(5/6)

  NormalElastic normal(double e_star, double g_star, double r_star, double delta) const {
    const double a = std::sqrt(r_star * delta);  // contact radius
    NormalElastic out;
    out.force = (4.0 / 3.0) * e_star * a * delta;
    out.normal_stiffness = 2.0 * e_star * a;
    out.tangential_stiffness = 8.0 * g_star * a;
    out.energy = (8.0 / 15.0) * e_star * a * delta * delta;
    return out;
  }
};

struct LinearSpringLaw {
  static constexpr LawKind kind = LawKind::linear;
  static constexpr std::string_view keyword = "linear";
  static constexpr double damping_factor = 1.0;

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
};

}  // namespace brash::dem
