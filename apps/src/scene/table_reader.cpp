#include "brash/app/scene/table_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"

namespace brash::app {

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
                         const schema::Section& section)
    : table_(table), file_(std::move(file)), path_(std::move(path)), resolved_(resolved), section_(section) {
  if (section_.open) return;
  for (auto&& [k, v] : table_) {
    const std::string key(k.str());
    if (section_.find(key)) continue;
    std::string msg = "unknown key";
    const std::string near = nearest_key(key, section_.names());
    if (!near.empty()) msg += " (did you mean " + key_path(near) + "?)";
    std::ostringstream os;
    os << file_;
    if (k.source().begin.line > 0)
      os << ":" << k.source().begin.line;
    else if (table_.source().begin.line > 0)
      os << ":" << table_.source().begin.line;
    os << ": " << key_path(key) << ": " << msg;
    throw InputError(os.str());
  }
}

const schema::Key& TableReader::row(const std::string& key) const {
  if (const schema::Key* k = section_.find(key)) return *k;
  if (section_.open && !section_.keys.empty()) return section_.keys.front();
  throw std::logic_error("scene schema: " + section_.path + " has no key " + key);
}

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

std::optional<double> TableReader::optional_number(const std::string& key) {
  const Range range = row(key).range;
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

double TableReader::number(const std::string& key) {
  if (auto v = optional_number(key)) return *v;
  const schema::Key& k = row(key);
  if (!std::holds_alternative<double>(k.def)) fail(key, "missing; expected a number " + k.range.text());
  const double d = std::get<double>(k.def);
  resolved_.insert_or_assign(key, d);
  return d;
}

double TableReader::required_number(const std::string& key) {
  if (auto v = optional_number(key)) return *v;
  fail(key, "missing; expected a number " + row(key).range.text());
}

double TableReader::number(const std::string& key, double fallback) {
  if (auto v = optional_number(key)) return *v;
  resolved_.insert_or_assign(key, fallback);
  return fallback;
}

std::int64_t TableReader::integer(const std::string& key) {
  const schema::Key& k = row(key);
  const toml::node* n = node(key);
  if (!n) {
    if (!std::holds_alternative<std::int64_t>(k.def)) fail(key, "missing; expected an integer");
    const std::int64_t d = std::get<std::int64_t>(k.def);
    resolved_.insert_or_assign(key, d);
    return d;
  }
  if (!n->is_integer()) fail(key, "expected an integer, got a " + describe(*n));
  const std::int64_t v = n->as_integer()->get();
  if (v < k.lo || v > k.hi) {
    fail(key, "expected an integer in [" + std::to_string(k.lo) + ", " + std::to_string(k.hi) + "], got " +
                  std::to_string(v));
  }
  resolved_.insert_or_assign(key, v);
  return v;
}

bool TableReader::boolean(const std::string& key) {
  const schema::Key& k = row(key);
  const toml::node* n = node(key);
  if (!n) {
    if (!std::holds_alternative<bool>(k.def)) fail(key, "missing; expected true or false");
    const bool d = std::get<bool>(k.def);
    resolved_.insert_or_assign(key, d);
    return d;
  }
  if (!n->is_boolean()) fail(key, "expected true or false, got a " + describe(*n));
  resolved_.insert_or_assign(key, n->as_boolean()->get());
  return n->as_boolean()->get();
}

std::string TableReader::string(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    node(key);
    resolved_.insert_or_assign(key, fallback);
    return fallback;
  }
  return string(key);
}

std::string TableReader::string(const std::string& key) {
  const schema::Key& k = row(key);
  const std::vector<std::string>& choices = k.choices;
  const toml::node* n = node(key);
  std::string v;
  if (!n) {
    if (!std::holds_alternative<std::string>(k.def)) {
      std::string list;
      for (const std::string& c : choices) list += (list.empty() ? "; one of \"" : ", \"") + c + "\"";
      fail(key, "missing; expected a string" + list);
    }
    v = std::get<std::string>(k.def);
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

dem::Vec3 TableReader::vec3(const std::string& key) {
  const schema::Key& k = row(key);
  const toml::node* n = node(key);
  dem::Vec3 v;
  if (!n) {
    if (!std::holds_alternative<dem::Vec3>(k.def)) fail(key, "missing; expected an array of three numbers");
    v = std::get<dem::Vec3>(k.def);
  } else {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(key, "expected an array of three numbers");
    for (int c = 0; c < 3; ++c) {
      const auto x = as_number(*a->get(std::size_t(c)));
      if (!x || !std::isfinite(*x)) fail(key, "expected an array of three finite numbers");
      v[c] = *x;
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

std::vector<std::string> TableReader::string_list(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<std::string> out;
  toml::array resolved;
  const schema::Key& k = row(key);
  std::string allowed;
  for (const std::string& c : k.choices) allowed += (allowed.empty() ? "" : ", ") + ("\"" + c + "\"");
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of strings (" + allowed + ")");
    for (const toml::node& e : *a) {
      if (!e.is_string()) fail(key, "expected an array of strings (" + allowed + ")");
      const std::string v = e.as_string()->get();
      if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(), v) == k.choices.end())
        fail(key, "\"" + v + "\" is not one of " + allowed);
      if (std::find(out.begin(), out.end(), v) != out.end()) fail(key, "\"" + v + "\" is listed twice");
      out.push_back(v);
      resolved.push_back(v);
    }
  }
  resolved_.insert_or_assign(key, resolved);
  return out;
}

void TableReader::applies(const std::string& field, const std::string& value) {
  const std::string prefix = field + " = ";
  for (const schema::Key& k : section_.keys) {
    if (k.applies.rfind(prefix, 0) != 0) continue;
    std::istringstream values(k.applies.substr(prefix.size()));
    bool applies = false;
    for (std::string v; std::getline(values, v, ',');) {
      v.erase(0, v.find_first_not_of(' '));
      applies = applies || v == value;
    }
    if (!applies) not_applicable_.emplace_back(k.name, " (" + field + " = \"" + value + "\")");
  }
}

void TableReader::unused(const std::vector<std::string>& keys) {
  for (const std::string& k : keys) unused_.push_back(k);
}

void TableReader::finish(std::vector<std::string>& unused_out) {
  for (auto&& [k, v] : table_) {
    const std::string key(k.str());
    const auto na = std::find_if(not_applicable_.begin(), not_applicable_.end(),
                                 [&](const auto& p) { return p.first == key; });
    if (na != not_applicable_.end()) {
      unused_out.push_back(key_path(key) + na->second);
      continue;
    }
    if (std::find(read_.begin(), read_.end(), key) != read_.end()) continue;
    unused_out.push_back(key_path(key));
  }
}

}  // namespace brash::app
