#pragma once
// Typed, range-checked reading of one TOML table of a scene against its schema section
// (schema.h): defaults, ranges and choices come from the section's rows. Every value read (or
// defaulted) is recorded in a "resolved" table, so `check` can print the scene with every default.
// A key the section does not know is an error at once (before any missing key of the table), with
// the nearest valid key suggested; a known key that was not read, or does not apply, is listed as
// unused at the end.
#include <toml++/toml.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brash/app/scene/schema.h"
#include "brash/dem/types.h"

namespace brash::app {

class TableReader {
 public:
  // `path` is the dotted path of this table ("run", "ice.0", "materials.ice").
  TableReader(const toml::table& table, std::string file, std::string path, toml::table& resolved,
              const schema::Section& section);

  // The key's value, else its schema default (an error where the key is required).
  double number(const std::string& key);
  // A default the caller works out (the schema row says how); the row's range applies.
  double number(const std::string& key, double fallback);
  std::optional<double> optional_number(const std::string& key);
  // A number this scene requires though the schema gives a default elsewhere.
  double required_number(const std::string& key);
  std::int64_t integer(const std::string& key);
  bool boolean(const std::string& key);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  dem::Vec3 vec3(const std::string& key);
  // One of the row's choices, mapped to an enum.
  template <class E>
  E choice(const std::string& key, const std::vector<std::pair<std::string, E>>& map) {
    const std::string w = string(key);
    for (const auto& c : map)
      if (c.first == w) return c.second;
    fail(key, "one of the listed words");
  }
  // A required array of two finite numbers; `what` says what they are, for the message.
  std::array<double, 2> number_pair(const std::string& key, const std::string& what);
  std::vector<std::int64_t> integer_list(const std::string& key);
  // An array of strings, each one of the row's choices.
  std::vector<std::string> string_list(const std::string& key);
  bool has(const std::string& key) const { return table_.contains(key); }
  const toml::node* node(const std::string& key);  // marks the key as read
  // The keys whose `applies` names `field` without `value` are listed as unused when present
  // (read or not), as "path.key (field = "value")".
  void applies(const std::string& field, const std::string& value);
  // Marks keys as "known but not applicable": they are reported as unused instead of read.
  void unused(const std::vector<std::string>& keys);
  // Unused keys appended to `unused_out`.
  void finish(std::vector<std::string>& unused_out);

  std::string where(const std::string& key) const;  // "file:line: path.key"
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  toml::table& resolved() { return resolved_; }

 private:
  const schema::Key& row(const std::string& key) const;
  const toml::table& table_;
  std::string file_;
  std::string path_;
  toml::table& resolved_;
  const schema::Section& section_;
  std::vector<std::string> read_;
  std::vector<std::string> unused_;
  std::vector<std::pair<std::string, std::string>> not_applicable_;  // key, reason
};

std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace brash::app
