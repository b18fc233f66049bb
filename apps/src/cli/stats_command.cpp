// `brash stats DIR/history.h5 [--from T] [--to T] [--threshold U] [--json]`: ice-load statistics of a
// finished run (docs/design/PHYSICS.md §4).
#include <cstdio>
#include <iostream>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/cli/commands.h"
#include "brash/app/output/summary.h"

namespace brash::app {
namespace {

void print_table(const StatsOptions& o, const RunLoadStatistics& r) {
  std::printf("ice load statistics of %s after t = %.6g s (%s)", o.history.string().c_str(), r.from,
              o.from >= 0.0 ? "--from" : "output.spin_up");
  if (o.to >= 0.0) std::printf(" up to t = %.6g s (--to)", r.to);
  std::printf("; history interval %.6g s\n", r.history_interval);
  std::printf(
      "peaks: excursions of the interval average above u = %.4g x its largest (%s); "
      "mean = mean of the peaks, significant = mean of their highest third\n",
      r.peak_threshold, o.threshold ? "--threshold" : "statistics.peak_threshold");
  std::printf("%10s %14s %16s %14s %14s %7s %11s %8s %12s\n", "direction", "mean (N)", "significant (N)",
              "maximum (N)", "time mean (N)", "peaks", "peaks/min", "loaded", "u (N)");
  const char* names[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const LoadStatistics& s = r.direction[std::size_t(d)];
    const double per_minute = s.window > 0.0 ? 60.0 * s.n_peaks / s.window : 0.0;
    std::printf("%10s %14.6g %16.6g %14.6g %14.6g %7d %11.4g %7.1f%% %12.4g\n", names[d], s.mean,
                s.significant, s.maximum, s.time_mean, s.n_peaks, per_minute, 100.0 * s.loaded_fraction,
                s.threshold);
  }
  if (r.coefficient_scale > 0.0) {
    const LoadStatistics& x = r.direction[0];
    const double c = r.coefficient_scale;
    std::printf(
        "force coefficient C = F_x/(rho_i v^2 D h), %s: mean %.4g, significant %.4g, maximum %.4g, "
        "time mean %.4g\n",
        r.coefficient_basis.c_str(), x.mean / c, x.significant / c, x.maximum / c, x.time_mean / c);
  }
}

}  // namespace

int stats_command(const StatsOptions& o) {
  const RunLoadStatistics r =
      history_load_statistics(o.history, o.from >= 0.0 ? std::optional<double>(o.from) : std::nullopt,
                              o.to >= 0.0 ? std::optional<double>(o.to) : std::nullopt, o.threshold);
  if (o.json) {
    std::cout << load_statistics_json(r).dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  } else {
    print_table(o, r);
  }
  if (r.direction[0].n_samples == 0)
    std::cerr << "brash: warning: the analysis window after t = " << r.from << " s is empty\n";
  return 0;
}

}  // namespace brash::app
