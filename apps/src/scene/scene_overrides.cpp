#include "brash/app/scene/scene_overrides.h"

#include <cctype>
#include <sstream>
#include <vector>

#include "brash/app/errors.h"

namespace brash::app {
namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool parse_index(const std::string& s, std::size_t& out) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stoul(s);
  return true;
}

}  // namespace

void apply_override(toml::table& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw InputError("--set " + assignment + ": expected KEY=VALUE (for example --set run.dt=1e-5)");
  }
  const std::string key = trim(assignment.substr(0, eq));
  const std::string text = trim(assignment.substr(eq + 1));
  if (key.empty()) throw InputError("--set " + assignment + ": empty key");

  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", text);  // a bare word: a string
  }
  const toml::node& value = *parsed.get("v");

  std::vector<std::string> segments;
  {
    std::stringstream ss(key);
    std::string seg;
    while (std::getline(ss, seg, '.')) {
      if (seg.empty()) throw InputError("--set " + key + ": empty segment in the key");
      segments.push_back(seg);
    }
  }
  toml::node* cur = &root;
  std::string done;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::string& seg = segments[s];
    const bool last = s + 1 == segments.size();
    if (toml::array* arr = cur->as_array()) {
      std::size_t idx = 0;
      if (!parse_index(seg, idx)) {
        if (arr->size() == 1) {  // the index of a one-element array may be left out
          cur = arr->get(0);
          --s;
          continue;
        }
        throw InputError("--set " + key + ": " + done + " is an array of " + std::to_string(arr->size()) +
                         " elements; give an index (" + done + ".0." + seg + ")");
      }
      if (idx >= arr->size()) {
        throw InputError("--set " + key + ": " + done + " has " + std::to_string(arr->size()) +
                         " elements, no index " + seg);
      }
      if (last) {
        arr->replace(arr->cbegin() + std::ptrdiff_t(idx), value);
        return;
      }
      cur = arr->get(idx);
    } else if (toml::table* tbl = cur->as_table()) {
      if (last) {
        tbl->insert_or_assign(seg, value);
        return;
      }
      if (!tbl->contains(seg)) tbl->insert(seg, toml::table{});
      cur = tbl->get(seg);
    } else {
      throw InputError("--set " + key + ": " + done + " is a value, not a table");
    }
    done += (done.empty() ? "" : ".") + seg;
  }
}

}  // namespace brash::app
