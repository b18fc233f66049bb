#include "brash/dem/contact_law_registry.h"

#include <array>

namespace brash::dem {
namespace {

struct LawEntry {
  std::string_view keyword;
  LawKind kind;
  ContactLaw (*make)(const ContactSettings&);
  std::span<const LawParameter> parameters;
  RestitutionForce restitution_force;
};

template <class Law>
ContactLaw make_law(const ContactSettings& s) {
  return Law::make(s);
}

#define BRASH_LAW_TABLE_ENTRY(Type, kind) \
  LawEntry { Type::keyword, LawKind::kind, &make_law<Type>, Type::parameters, &Type::restitution_force }
const std::array kLaws{BRASH_CONTACT_LAWS(BRASH_LAW_TABLE_ENTRY, BRASH_LAW_COMMA)};
#undef BRASH_LAW_TABLE_ENTRY

const LawEntry& entry(LawKind kind) {
  for (const LawEntry& e : kLaws)
    if (e.kind == kind) return e;
  return kLaws.front();
}

}  // namespace

std::optional<LawKind> law_from_keyword(std::string_view keyword) {
  for (const LawEntry& e : kLaws)
    if (e.keyword == keyword) return e.kind;
  return std::nullopt;
}

std::string_view law_keyword(LawKind kind) { return entry(kind).keyword; }

std::vector<std::string> law_keywords() {
  std::vector<std::string> out;
  for (const LawEntry& e : kLaws) out.emplace_back(e.keyword);
  return out;
}

std::span<const LawParameter> law_parameters(LawKind kind) { return entry(kind).parameters; }

ContactLaw make_contact_law(const ContactSettings& settings) { return entry(settings.law).make(settings); }

RestitutionForce restitution_force(LawKind kind) { return entry(kind).restitution_force; }

}  // namespace brash::dem
