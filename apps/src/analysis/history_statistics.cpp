#include "brash/app/analysis/history_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "brash/app/errors.h"
#include "brash/app/output/h5.h"

namespace brash::app {
namespace {

std::vector<double> read_series(const h5::File& f, const char* name) {
  if (!f.exists("/ice_load") && std::string(name).rfind("/ice_load", 0) == 0)
    throw InputError(f.file_name() + ": no /ice_load datasets (the run had no structure)");
  if (!f.exists(name)) throw InputError(f.file_name() + ": no dataset " + name);
  return f.dataset(name).read_doubles();
}

// ρ_i·v²·D·h from the history's typed attributes (see RunLoadStatistics), or 0.
double coefficient_scale(const h5::File& f, std::string& basis) {
  auto attribute = [&](const char* name) { return f.has_attribute(name) ? f.double_attribute(name) : 0.0; };
  const double h = attribute("ice_thickness"), rho = attribute("ice_density"), v = attribute("drive_speed");
  const double D = attribute("structure_outer_diameter");
  if (!(h > 0.0 && rho > 0.0 && D > 0.0 && v > 0.0)) return 0.0;
  std::ostringstream os;
  os << "rho_i = " << rho << " kg/m3, v = " << v << " m/s (" << f.string_attribute("drive_basis")
     << "), D = " << D << " m, h = " << h << " m";
  basis = os.str();
  return rho * v * v * D * h;
}

}  // namespace

RunLoadStatistics history_load_statistics(const std::filesystem::path& history, std::optional<double> from,
                                          std::optional<double> to, std::optional<double> threshold) {
  const std::string file = history.string();
  std::vector<double> t, avg, mx;
  RunLoadStatistics out;
  try {
    const h5::File f = h5::File::open(history);
    t = read_series(f, "/time");
    avg = read_series(f, "/ice_load/force");
    mx = read_series(f, "/ice_load/force_max");
    // Histories of brash before these attributes existed start the window at 0 unless --from.
    out.from = from ? *from : (f.has_attribute("spin_up") ? f.double_attribute("spin_up") : 0.0);
    out.to = to ? *to : std::numeric_limits<double>::infinity();
    if (!(out.to > out.from))
      throw InputError(file + ": the analysis window needs --to > --from (or output.spin_up)");
    out.coefficient_scale = coefficient_scale(f, out.coefficient_basis);
    if (threshold) {
      out.peak_threshold = *threshold;
    } else if (f.has_attribute("peak_threshold")) {
      out.peak_threshold = f.double_attribute("peak_threshold");
    }
    if (!(out.peak_threshold > 0.0 && out.peak_threshold < 1.0))
      throw InputError(file + ": peak threshold " + std::to_string(out.peak_threshold) +
                       ": expected a number in (0, 1), a fraction of the largest interval average");
  } catch (const h5::Error& e) {
    throw InputError(std::string(e.what()) + " (not a readable brash history?)");
  }
  const std::size_t rows = std::min({t.size(), avg.size() / 3, mx.size() / 3});
  out.history_interval = rows > 1 ? t[1] - t[0] : (rows ? t[0] : 0.0);
  t.resize(rows);
  for (int d = 0; d < 3; ++d) {
    std::vector<double> a(rows), m(rows);
    for (std::size_t k = 0; k < rows; ++k) {
      a[k] = avg[3 * k + std::size_t(d)];
      m[k] = mx[3 * k + std::size_t(d)];
    }
    out.direction[std::size_t(d)] = load_statistics(t, a, m, out.from, out.to, out.peak_threshold);
  }
  return out;
}

}  // namespace brash::app
