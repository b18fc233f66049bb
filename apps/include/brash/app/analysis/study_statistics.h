#pragma once
// Statistics across the seeds of a study setting, and the splitting of --vary value lists.
#include <string>
#include <vector>

namespace brash::app {

struct MeanInterval {
  double mean = 0.0;
  double half_width = 0.0;  // 95 % confidence: t(0.975, n−1)·s/√n; NaN for n < 2
  int n = 0;
};
MeanInterval mean_interval(const std::vector<double>& x);

// Two-sided 97.5 % quantile of Student's t with `dof` degrees of freedom (dof ≥ 1).
double student_t975(int dof);

// Splits at commas outside brackets, braces and quotes: "0.05,[0.1, 0, 0]" → {"0.05", "[0.1, 0, 0]"}.
std::vector<std::string> split_top_level(const std::string& text);

}  // namespace brash::app
