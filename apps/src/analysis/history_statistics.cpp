#include "brash/app/analysis/history_statistics.h"

#include <toml++/toml.h>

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

// The resolved scene stored in the root attribute `scene` (empty table if absent or unreadable).
toml::table stored_scene(const h5::File& f) {
  if (!f.has_attribute("scene")) return {};
  try {
    return toml::parse(f.string_attribute("scene"));
  } catch (const toml::parse_error&) {
    return {};
  }
}

double norm_of(const toml::node_view<const toml::node> v) {
  const toml::array* a = v.as_array();
  if (!a || a->size() != 3) return -1.0;
  double s = 0.0;
  for (std::size_t k = 0; k < 3; ++k) s += std::pow(a->get(k)->value_or(0.0), 2);
  return std::sqrt(s);
}

// ρ_i·v²·D·h of the stored scene (see RunLoadStatistics), or 0.
double coefficient_scale(const toml::table& scene, double stored_diameter, std::string& basis) {
  const auto ice = scene["ice"][0];
  const double h = ice["thickness"].value_or(0.0);
  const std::string material = ice["material"].value_or(std::string());
  const double rho = scene["materials"][material]["density"].value_or(0.0);
  const double D =
      stored_diameter > 0.0 ? stored_diameter : scene["structure"]["cylinder"]["diameter"].value_or(0.0);
  double v = norm_of(ice["pusher"]["velocity"]);
  std::string from = "pusher velocity";
  if (v < 0.0) v = norm_of(ice["velocity"]), from = "ice velocity";
  if (v < 0.0) v = norm_of(scene["water"]["current"]), from = "current";
  if (!(h > 0.0 && rho > 0.0 && D > 0.0 && v > 0.0)) return 0.0;
  std::ostringstream os;
  os << "rho_i = " << rho << " kg/m3, v = " << v << " m/s (" << from << "), D = " << D << " m, h = " << h
     << " m";
  basis = os.str();
  return rho * v * v * D * h;
}

}  // namespace

RunLoadStatistics history_load_statistics(const std::filesystem::path& history, std::optional<double> from,
                                          std::optional<double> to) {
  const std::string file = history.string();
  std::vector<double> t, avg, mx;
  RunLoadStatistics out;
  try {
    const h5::File f = h5::File::open(history);
    t = read_series(f, "/time");
    avg = read_series(f, "/ice_load/force");
    mx = read_series(f, "/ice_load/force_max");
    const toml::table scene = stored_scene(f);
    out.from = from ? *from : scene["output"]["spin_up"].value_or(0.0);
    out.to = to ? *to : std::numeric_limits<double>::infinity();
    if (!(out.to > out.from))
      throw InputError(file + ": the analysis window needs --to > --from (or output.spin_up)");
    const double diameter =
        f.has_attribute("structure_outer_diameter") ? f.double_attribute("structure_outer_diameter") : 0.0;
    out.coefficient_scale = coefficient_scale(scene, diameter, out.coefficient_basis);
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
    out.direction[std::size_t(d)] = load_statistics(t, a, m, out.from, out.to);
  }
  return out;
}

}  // namespace brash::app
