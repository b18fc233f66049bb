#pragma once
// The one registry that maps a scene keyword to a typed contact law, once, at scene load
// (docs/design/ARCHITECTURE.md "Extension points"). The variant and the table come from the list
// of laws (laws/law_list.h): a new law is its header and its line there.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "brash/dem/contact_kernel.h"
#include "brash/dem/contact_law.h"
#include "brash/dem/contact_params.h"

namespace brash::dem {

#define BRASH_LAW_TYPE_ENTRY(Type, kind) Type
using ContactLaw = std::variant<BRASH_CONTACT_LAWS(BRASH_LAW_TYPE_ENTRY, BRASH_LAW_COMMA)>;
#undef BRASH_LAW_TYPE_ENTRY

std::optional<LawKind> law_from_keyword(std::string_view keyword);
std::string_view law_keyword(LawKind kind);
std::vector<std::string> law_keywords();
// The law's scene parameters ([contact] keys that apply with it).
std::span<const LawParameter> law_parameters(LawKind kind);
ContactLaw make_contact_law(const ContactSettings& settings);
// The dimensionless force of the law's restitution mapping at overlap x and rate v (PHYSICS.md §1.1).
using RestitutionForce = double (*)(double gamma, double x, double v);
RestitutionForce restitution_force(LawKind kind);

// The springs of a contact at the peak of an impact at relative speed v (the law's impact overlap
// of docs/design/PHYSICS.md §1.4), for time-step and coupling limits.
template <class Law>
NormalElastic spring_at_impact(const Law& law, const PairParams& pp, double m_star, double r_star, double v) {
  const double overlap = law.impact_overlap(pp.e_star, r_star, m_star, v);
  return law.normal(pp.e_star, pp.g_star, r_star, overlap);
}
inline NormalElastic spring_at_impact(const ContactLaw& law, const PairParams& pp, double m_star,
                                      double r_star, double v) {
  return std::visit([&](const auto& l) { return spring_at_impact(l, pp, m_star, r_star, v); }, law);
}

}  // namespace brash::dem
