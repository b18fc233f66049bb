#pragma once
// The scene schema (docs/design/INTERFACE.md "Scene files"): every table of a scene as rows of
// (key, type, default, range, the models or kinds it applies to, one line of doc). The reader
// takes defaults, ranges and choices from here, unknown and unused keys are found from here, and
// docs/scenes.md is generated from here (`brash schema`; a test compares it with the page).
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "brash/dem/types.h"

namespace brash::app {

// A closed or open interval of numbers.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  std::string text() const;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
};
inline Range positive() { return {0.0, 1e308, true, false}; }
inline Range non_negative() { return {0.0, 1e308, false, false}; }
inline Range any_number() { return {}; }

namespace schema {

struct Required {};  // no default: the key must be given (where it applies)
// A default the reader works out from other keys; `text` says how, for the page.
struct Computed {
  std::string text;
};
using Default = std::variant<Required, Computed, double, std::int64_t, bool, std::string, dem::Vec3>;

struct Key {
  std::string name;
  std::string type;  // as the page shows it: number, integer, boolean, string, [x, y, z], table, …
  Default def = Required{};
  Range range{};  // numbers
  std::int64_t lo = std::numeric_limits<std::int64_t>::min(), hi = std::numeric_limits<std::int64_t>::max();
  std::vector<std::string> choices;  // strings
  // Where it applies: empty for always, else "FIELD = V1, V2" (the table's FIELD has one of the
  // values); elsewhere the key is listed as unused.
  std::string applies;
  std::string doc;
};

struct Section {
  std::string path;   // dotted, N for an index: "run", "ice.N.bonds", "structure.waterline"
  std::string title;  // the page's heading
  std::string doc;    // the page's paragraph before the table
  std::vector<Key> keys;
  bool open = false;  // any key name (a table of named entries, structure.monitor)
  const Key* find(const std::string& name) const;
  std::vector<std::string> names() const;
};

// Every section, in the page's order.
const std::vector<Section>& sections();
// The section of `path` (dotted, N for an index); throws std::logic_error for an unknown one.
const Section& section(const std::string& path);
// docs/scenes.md.
// The generated key reference, one page: "scenes" (docs/scenes.md: every table but the ice bodies and
// the structure), "ice" (docs/scenes-ice.md) or "structure" (docs/scenes-structure.md).
std::string markdown(const std::string& page);

}  // namespace schema
}  // namespace brash::app
