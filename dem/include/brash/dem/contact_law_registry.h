#pragma once
// The one registry that maps a scene keyword to a typed contact law, once, at scene load
// (ARCHITECTURE.md "Extension points"). Adding a law: a new *_law struct in contact_law.h (or its own
// header), a row in the table of contact_law_registry.cpp, and an alternative in ContactLaw.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "brash/dem/contact_law.h"
#include "brash/dem/contact_params.h"

namespace brash::dem {

using ContactLaw = std::variant<HertzMindlinLaw, LinearSpringLaw>;

std::optional<LawKind> law_from_keyword(std::string_view keyword);
std::string_view law_keyword(LawKind kind);
std::vector<std::string> law_keywords();
ContactLaw make_contact_law(const ContactSettings& settings);

}  // namespace brash::dem
