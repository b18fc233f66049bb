// `brash stats DIR/history.h5 [--from T] [--to T]`: ice-load statistics of a finished run (docs/design/PHYSICS.md §4).
#include <cstdio>
#include <iostream>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/cli/commands.h"

namespace brash::app {

int stats_command(const StatsOptions& o) {
  const RunLoadStatistics r =
      history_load_statistics(o.history, o.from >= 0.0 ? std::optional<double>(o.from) : std::nullopt,
                              o.to >= 0.0 ? std::optional<double>(o.to) : std::nullopt);
  std::printf("ice load statistics of %s after t = %.6g s (%s)", o.history.string().c_str(), r.from,
              o.from >= 0.0 ? "--from" : "output.spin_up");
  if (o.to >= 0.0) std::printf(" up to t = %.6g s (--to)", r.to);
  std::printf("; history interval %.6g s\n", r.history_interval);
  std::printf("%10s %14s %14s %14s %8s\n", "direction", "mean (N)", "significant (N)", "maximum (N)",
              "peaks");
  const char* names[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const LoadStatistics& s = r.direction[std::size_t(d)];
    std::printf("%10s %14.6g %14.6g %14.6g %8d\n", names[d], s.mean, s.significant, s.maximum, s.n_peaks);
  }
  if (r.coefficient_scale > 0.0) {
    const LoadStatistics& x = r.direction[0];
    const double c = r.coefficient_scale;
    std::printf("force coefficient C = F_x/(rho_i v^2 D h), %s: mean %.4g, significant %.4g, maximum %.4g\n",
                r.coefficient_basis.c_str(), x.mean / c, x.significant / c, x.maximum / c);
  }
  if (r.direction[0].n_samples == 0)
    std::cerr << "brash: warning: the analysis window after t = " << r.from << " s is empty\n";
  return 0;
}

}  // namespace brash::app
