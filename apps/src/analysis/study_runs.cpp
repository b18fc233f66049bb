#include "brash/app/analysis/study_runs.h"

#include <cstdlib>
#include <fstream>

#include "brash/app/errors.h"

namespace brash::app {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    q.push_back(c);
    if (c == '"') q.push_back('"');
  }
  return q + "\"";
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        fields.back() += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

FinishedRuns read_runs_csv(const std::filesystem::path& file, const std::vector<std::string>& keys) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read");
  FinishedRuns r;
  std::string line;
  if (!std::getline(in, line)) return r;  // empty: no run finished
  const std::vector<std::string> head = split_csv_line(line);
  const std::size_t first = keys.size() + 2;  // setting, the keys, seed
  bool ok = head.size() > first && head[0] == "setting" && head[first - 1] == "seed";
  for (std::size_t k = 0; ok && k < keys.size(); ++k) ok = head[k + 1] == keys[k];
  if (!ok) {
    std::string expected = "setting";
    for (const std::string& k : keys) {
      expected += ',';
      expected += csv_field(k);  // (not "," + …: GCC 12's bogus -Wrestrict, its bug 105329)
    }
    throw InputError(file.string() + ":1: expected the header " + expected +
                     ",seed,... (the same --vary keys, in the same order)");
  }
  r.columns.assign(head.begin() + std::ptrdiff_t(first), head.end());
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if (f.size() != head.size()) {
      throw InputError(where + "expected " + std::to_string(head.size()) + " fields, found " +
                       std::to_string(f.size()));
    }
    FinishedRun run;
    char* end = nullptr;
    const long long setting = std::strtoll(f[0].c_str(), &end, 10);
    if (f[0].empty() || *end != '\0' || setting < 0)
      throw InputError(where + "setting: expected an index, found '" + f[0] + "'");
    run.setting = std::size_t(setting);
    run.values.assign(f.begin() + 1, f.begin() + std::ptrdiff_t(first - 1));
    run.seed = std::strtoll(f[first - 1].c_str(), &end, 10);
    if (f[first - 1].empty() || *end != '\0')
      throw InputError(where + "seed: expected an integer, found '" + f[first - 1] + "'");
    for (std::size_t k = first; k < f.size(); ++k) {
      const double v = std::strtod(f[k].c_str(), &end);
      if (f[k].empty() || *end != '\0')
        throw InputError(where + head[k] + ": expected a number, found '" + f[k] + "'");
      run.quantities.push_back(v);
    }
    run.line = line;
    r.runs.push_back(std::move(run));
  }
  return r;
}

}  // namespace brash::app
