#pragma once
// The one registry that maps a scene keyword to a typed contact law, once, at scene load
// (docs/design/ARCHITECTURE.md "Extension points"). The variant and the table come from the list
// of laws (laws/law_list.h): a new law is its header and its line there.
#include <algorithm>
#include <cmath>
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

// The springs of a crushing contact at its cap, the largest force it carries elastically: p·A with
// A the crushing face `face_area` and p the crushing pressure p_c, or the ductile pressure where the
// rate law's is higher (docs/failure-laws.md "Local crushing", "Rate-dependent crushing"). Zero
// springs without a cap or with the cap on the contact's own area (crushing_face = false), which
// grows with the overlap and bounds nothing.
template <class Law>
NormalElastic spring_at_cap(const Law& law, const PairParams& pp, double r_star, double face_area) {
  if (!pp.crushing() || !(face_area > 0.0)) return {};
  const double p = std::isfinite(pp.ductile_pressure) ? std::max(pp.crush_pressure, pp.ductile_pressure)
                                                      : pp.crush_pressure;
  return law.normal(pp.e_star, pp.g_star, r_star, law.elastic_overlap(pp.e_star, r_star, p * face_area));
}
// The stiffest springs a contact reaches, for the time step (PHYSICS.md §1.4): those of an impact at
// v, or at the crushing cap where that is stiffer (a crushing contact is loaded to its cap however
// slowly it closes). `face_area` as for spring_at_cap (0: none).
template <class Law>
NormalElastic spring_envelope(const Law& law, const PairParams& pp, double m_star, double r_star, double v,
                              double face_area) {
  NormalElastic el = spring_at_impact(law, pp, m_star, r_star, v);
  const NormalElastic cap = spring_at_cap(law, pp, r_star, face_area);
  el.normal_stiffness = std::max(el.normal_stiffness, cap.normal_stiffness);
  el.tangential_stiffness = std::max(el.tangential_stiffness, cap.tangential_stiffness);
  return el;
}
inline NormalElastic spring_envelope(const ContactLaw& law, const PairParams& pp, double m_star,
                                     double r_star, double v, double face_area) {
  return std::visit([&](const auto& l) { return spring_envelope(l, pp, m_star, r_star, v, face_area); }, law);
}

}  // namespace brash::dem
