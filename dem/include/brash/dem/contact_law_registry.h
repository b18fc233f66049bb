#pragma once
// The one registry that maps a scene keyword to a typed contact law, once, at scene load
// (docs/design/ARCHITECTURE.md "Extension points"). Adding a law: a new *_law struct in contact_law.h (or its own
// header), a row in the table of contact_law_registry.cpp, and an alternative in ContactLaw.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "brash/dem/contact_kernel.h"
#include "brash/dem/contact_law.h"
#include "brash/dem/contact_params.h"

namespace brash::dem {

using ContactLaw = std::variant<HertzMindlinLaw, LinearSpringLaw>;

std::optional<LawKind> law_from_keyword(std::string_view keyword);
std::string_view law_keyword(LawKind kind);
std::vector<std::string> law_keywords();
ContactLaw make_contact_law(const ContactSettings& settings);

// The springs of a contact at the peak of an impact at relative speed v (Hertz: at the overlap
// δmax of docs/design/PHYSICS.md §1.4; linear: the law's constant stiffness), for time-step and coupling limits.
template <class Law>
NormalElastic spring_at_impact(const Law& law, const PairParams& pp, double m_star, double r_star, double v) {
  double overlap = 1.0;
  if constexpr (Law::kind == LawKind::hertz) overlap = hertz_impact_overlap(pp.e_star, r_star, m_star, v);
  return law.normal(pp.e_star, pp.g_star, r_star, overlap);
}
inline NormalElastic spring_at_impact(const ContactLaw& law, const PairParams& pp, double m_star,
                                      double r_star, double v) {
  return std::visit([&](const auto& l) { return spring_at_impact(l, pp, m_star, r_star, v); }, law);
}

}  // namespace brash::dem
