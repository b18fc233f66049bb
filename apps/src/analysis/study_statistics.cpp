#include "brash/app/analysis/study_statistics.h"

#include <cmath>

namespace brash::app {

double student_t975(int dof) {
  // Abramowitz & Stegun, Table 26.10 (t at P = 0.975), dof 1–30; beyond 30, the Cornish–Fisher series
  // z + (z³ + z)/(4ν) + (5z⁵ + 16z³ + 3z)/(96ν²), within 1e-4 there.
  static const double table[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                   2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                   2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return NAN;
  if (dof <= 30) return table[dof - 1];
  const double z = 1.959964, v = dof;
  return z + (z * z * z + z) / (4 * v) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * v * v);
}

MeanInterval mean_interval(const std::vector<double>& x) {
  MeanInterval m;
  m.n = int(x.size());
  if (x.empty()) return {NAN, NAN, 0};
  double s = 0.0;
  for (double v : x) s += v;
  m.mean = s / double(x.size());
  if (x.size() < 2) {
    m.half_width = NAN;
    return m;
  }
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  const double sd = std::sqrt(ss / double(x.size() - 1));
  m.half_width = student_t975(int(x.size()) - 1) * sd / std::sqrt(double(x.size()));
  return m;
}

std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  for (std::string& s : out) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

}  // namespace brash::app
