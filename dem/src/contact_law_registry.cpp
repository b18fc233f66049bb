#include "brash/dem/contact_law_registry.h"

#include <array>

namespace brash::dem {
namespace {

struct LawEntry {
  std::string_view keyword;
  LawKind kind;
  ContactLaw (*make)(const ContactSettings&);
};

const std::array<LawEntry, 2> kLaws{{
    {HertzMindlinLaw::keyword, LawKind::hertz,
     [](const ContactSettings&) -> ContactLaw { return HertzMindlinLaw{}; }},
    {LinearSpringLaw::keyword, LawKind::linear,
     [](const ContactSettings& s) -> ContactLaw {
       return LinearSpringLaw{s.linear_stiffness, s.tangential_ratio};
     }},
}};

}  // namespace

std::optional<LawKind> law_from_keyword(std::string_view keyword) {
  for (const LawEntry& e : kLaws)
    if (e.keyword == keyword) return e.kind;
  return std::nullopt;
}

std::string_view law_keyword(LawKind kind) {
  for (const LawEntry& e : kLaws)
    if (e.kind == kind) return e.keyword;
  return "?";
}

std::vector<std::string> law_keywords() {
  std::vector<std::string> out;
  for (const LawEntry& e : kLaws) out.emplace_back(e.keyword);
  return out;
}

ContactLaw make_contact_law(const ContactSettings& settings) {
  for (const LawEntry& e : kLaws)
    if (e.kind == settings.law) return e.make(settings);
  return HertzMindlinLaw{};
}

}  // namespace brash::dem
