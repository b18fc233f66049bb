#pragma once
// `--set KEY=VALUE` overrides of a parsed scene (docs/design/INTERFACE.md "Command line").
#include <toml++/toml.h>

#include <string>

namespace brash::app {

// KEY is a dotted path (`run.dt`, `ice.0.layers`; the index of a one-element array of tables may be
// left out); VALUE is written as in TOML, a bare word being taken as a string. Throws InputError.
void apply_override(toml::table& root, const std::string& assignment);

}  // namespace brash::app
