#pragma once
// Typed, range-checked reading of one TOML table of a scene. Every value read (or defaulted) is
// recorded in a "resolved" table, so `check` can print the scene with every default; every key
// present but not read is reported at the end: unknown keys are errors (with the nearest valid key
// suggested), known keys that do not apply are listed as unused.
#include <toml++/toml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "brash/dem/types.h"

namespace brash::app {

struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  std::string text() const;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
};
inline Range positive() { return {0.0, 1e308, true, false}; }
inline Range non_negative() { return {0.0, 1e308, false, false}; }
inline Range any_number() { return {}; }

class TableReader {
 public:
  // `path` is the dotted path of this table ("run", "ice.0", "materials.ice"); `known` lists every
  // key valid in it (for unknown-key detection and suggestions).
  TableReader(const toml::table& table, std::string file, std::string path, toml::table& resolved,
              std::vector<std::string> known);

  double number(const std::string& key, std::optional<double> fallback, Range range);
  std::optional<double> optional_number(const std::string& key, Range range);
  std::int64_t integer(const std::string& key, std::optional<std::int64_t> fallback, std::int64_t lo,
                       std::int64_t hi);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, std::optional<std::string> fallback,
                     const std::vector<std::string>& choices = {});
  // One of `choices` (the scene's word → the enum), read as a string.
  template <class E>
  E choice(const std::string& key, const std::string& fallback,
           const std::vector<std::pair<std::string, E>>& choices) {
    std::vector<std::string> words;
    for (const auto& c : choices) words.push_back(c.first);
    const std::string w = string(key, fallback, words);
    for (const auto& c : choices)
      if (c.first == w) return c.second;
    fail(key, "one of the listed words");
  }
  dem::Vec3 vec3(const std::string& key, std::optional<dem::Vec3> fallback);
  // A required array of two finite numbers; `what` says what they are, for the message.
  std::array<double, 2> number_pair(const std::string& key, const std::string& what);
  std::vector<std::int64_t> integer_list(const std::string& key);
  bool has(const std::string& key) const { return table_.contains(key); }
  const toml::node* node(const std::string& key);  // marks the key as read
  // Marks keys as "known but not applicable": they are reported as unused instead of read.
  void unused(const std::vector<std::string>& keys);
  // Errors for keys neither read nor marked; unused ones appended to `unused_out`.
  void finish(std::vector<std::string>& unused_out);

  std::string where(const std::string& key) const;  // "file:line: path.key"
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  toml::table& resolved() { return resolved_; }

 private:
  const toml::table& table_;
  std::string file_;
  std::string path_;
  toml::table& resolved_;
  std::vector<std::string> known_;
  std::vector<std::string> read_;
  std::vector<std::string> unused_;
};

std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace brash::app
