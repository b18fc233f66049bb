#include "brash/app/scene/table_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"

namespace brash::app {

std::string Range::text() const {
  std::ostringstream os;
  os.precision(6);
  if (lo <= -1e308 && hi >= 1e308) return "any number";
  if (hi >= 1e308) {
    os << (lo_open ? "> " : "≥ ") << lo;
    return os.str();
  }
  os << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return os.str();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 1000;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best_d <= std::max<std::size_t>(3, key.size() / 2) ? best : std::string();
}

TableReader::TableReader(const toml::table& table, std::string file, std::string path, toml::table& resolved,
                         std::vector<std::string> known)
    : table_(table),
      file_(std::move(file)),
      path_(std::move(path)),
      resolved_(resolved),
      known_(std::move(known)) {}

std::string TableReader::where(const std::string& key) const {
  std::ostringstream os;
  os << file_;
  const toml::node* n = table_.get(key);
  if (n && n->source().begin.line > 0)
    os << ":" << n->source().begin.line;
  else if (table_.source().begin.line > 0)
    os << ":" << table_.source().begin.line;
  os << ": " << key_path(key);
  return os.str();
}

void TableReader::fail(const std::string& key, const std::string& expected) const {
  throw InputError(where(key) + ": " + expected);
}

const toml::node* TableReader::node(const std::string& key) {
  read_.push_back(key);
  return table_.get(key);
}

static std::optional<double> as_number(const toml::node& n) {
  if (n.is_floating_point()) return n.as_floating_point()->get();
  if (n.is_integer()) return double(n.as_integer()->get());
  return std::nullopt;
}

static std::string describe(const toml::node& n) {
  std::ostringstream os;
  os << n.type();
  return os.str();
}

std::optional<double> TableReader::optional_number(const std::string& key, Range range) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const auto v = as_number(*n);
  if (!v) fail(key, "expected a number, got a " + describe(*n));
  if (!std::isfinite(*v) || !range.contains(*v)) {
    std::ostringstream os;
    os << "expected a number " << range.text() << ", got " << *v;
    fail(key, os.str());
  }
  resolved_.insert_or_assign(key, *v);
  return v;
}

double TableReader::number(const std::string& key, std::optional<double> fallback, Range range) {
  if (auto v = optional_number(key, range)) return *v;
  if (!fallback) fail(key, "missing; expected a number " + range.text());
  resolved_.insert_or_assign(key, *fallback);
  return *fallback;
}

std::int64_t TableReader::integer(const std::string& key, std::optional<std::int64_t> fallback,
                                  std::int64_t lo, std::int64_t hi) {
  const toml::node* n = node(key);
  if (!n) {
    if (!fallback) fail(key, "missing; expected an integer");
    resolved_.insert_or_assign(key, *fallback);
    return *fallback;
  }
  if (!n->is_integer()) fail(key, "expected an integer, got a " + describe(*n));
  const std::int64_t v = n->as_integer()->get();
  if (v < lo || v > hi) {
    fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  }
  resolved_.insert_or_assign(key, v);
  return v;
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  const toml::node* n = node(key);
  if (!n) {
    resolved_.insert_or_assign(key, fallback);
    return fallback;
  }
  if (!n->is_boolean()) fail(key, "expected true or false, got a " + describe(*n));
  resolved_.insert_or_assign(key, n->as_boolean()->get());
  return n->as_boolean()->get();
}

std::string TableReader::string(const std::string& key, std::optional<std::string> fallback,
                                const std::vector<std::string>& choices) {
  const toml::node* n = node(key);
  std::string v;
  if (!n) {
    if (!fallback) fail(key, "missing; expected a string");
    v = *fallback;
  } else {
    if (!n->is_string()) fail(key, "expected a string, got a " + describe(*n));
    v = n->as_string()->get();
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
    fail(key, "expected one of " + list + ", got \"" + v + "\"");
  }
  resolved_.insert_or_assign(key, v);
  return v;
}

dem::Vec3 TableReader::vec3(const std::string& key, std::optional<dem::Vec3> fallback) {
  const toml::node* n = node(key);
  dem::Vec3 v;
  if (!n) {
    if (!fallback) fail(key, "missing; expected an array of three numbers");
    v = *fallback;
  } else {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(key, "expected an array of three numbers");
    for (int k = 0; k < 3; ++k) {
      const auto x = as_number(*a->get(k));
      if (!x || !std::isfinite(*x)) fail(key, "expected an array of three finite numbers");
      v[k] = *x;
    }
  }
  resolved_.insert_or_assign(key, toml::array{v.x(), v.y(), v.z()});
  return v;
}

std::array<double, 2> TableReader::number_pair(const std::string& key, const std::string& what) {
  const toml::node* n = node(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->size() != 2) fail(key, n ? "expected " + what : "missing; expected " + what);
  std::array<double, 2> v{};
  for (int k = 0; k < 2; ++k) {
    const auto x = as_number(*a->get(std::size_t(k)));
    if (!x || !std::isfinite(*x)) fail(key, "expected " + what + " (finite numbers)");
    v[std::size_t(k)] = *x;
  }
  resolved_.insert_or_assign(key, toml::array{v[0], v[1]});
  return v;
}

std::vector<std::int64_t> TableReader::integer_list(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<std::int64_t> out;
  toml::array resolved;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of integers");
    for (const toml::node& e : *a) {
      if (!e.is_integer()) fail(key, "expected an array of integers");
      out.push_back(e.as_integer()->get());
      resolved.push_back(out.back());
    }
  }
  resolved_.insert_or_assign(key, resolved);
  return out;
}

void TableReader::unused(const std::vector<std::string>& keys) {
  for (const std::string& k : keys) unused_.push_back(k);
}

void TableReader::finish(std::vector<std::string>& unused_out) {
  for (auto&& [k, v] : table_) {
    const std::string key(k.str());
    if (std::find(read_.begin(), read_.end(), key) != read_.end()) continue;
    if (std::find(unused_.begin(), unused_.end(), key) != unused_.end()) {
      unused_out.push_back(key_path(key));
      continue;
    }
    const bool is_known = std::find(known_.begin(), known_.end(), key) != known_.end();
    if (is_known) {
      unused_out.push_back(key_path(key));
      continue;
    }
    std::string msg = "unknown key";
    const std::string near = nearest_key(key, known_);
    if (!near.empty()) msg += " (did you mean " + key_path(near) + "?)";
    std::ostringstream os;
    os << file_;
    if (k.source().begin.line > 0)
      os << ":" << k.source().begin.line;
    else if (v.source().begin.line > 0)
      os << ":" << v.source().begin.line;
    os << ": " << key_path(key) << ": " << msg;
    throw InputError(os.str());
  }
}

}  // namespace brash::app
