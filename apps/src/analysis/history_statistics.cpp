#include "brash/app/analysis/history_statistics.h"

#include <hdf5.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "brash/app/errors.h"

namespace brash::app {
namespace {

std::vector<double> read_series(hid_t f, const std::string& file, const char* name) {
  if (H5Lexists(f, "/ice_load", H5P_DEFAULT) <= 0 && std::string(name).rfind("/ice_load", 0) == 0) {
    throw InputError(file + ": no /ice_load datasets (the run had no structure)");
  }
  const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
  if (ds < 0) throw InputError(file + ": no dataset " + name);
  const hid_t sp = H5Dget_space(ds);
  std::vector<double> v(std::size_t(H5Sget_simple_extent_npoints(sp)));
  if (!v.empty()) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(sp);
  H5Dclose(ds);
  return v;
}

// The resolved scene stored in the root attribute `scene` (empty table if absent or unreadable).
toml::table stored_scene(hid_t f) {
  if (H5Aexists(f, "scene") <= 0) return {};
  const hid_t a = H5Aopen(f, "scene", H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(a, type, text.data());
  H5Tclose(type);
  H5Aclose(a);
  try {
    return toml::parse(text.c_str());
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
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(file + ": cannot open as an HDF5 history file");
  std::vector<double> t, avg, mx;
  RunLoadStatistics out;
  try {
    t = read_series(f, file, "/time");
    avg = read_series(f, file, "/ice_load/force");
    mx = read_series(f, file, "/ice_load/force_max");
    const toml::table scene = stored_scene(f);
    out.from = from ? *from : scene["output"]["spin_up"].value_or(0.0);
    out.to = to ? *to : std::numeric_limits<double>::infinity();
    if (!(out.to > out.from))
      throw InputError(file + ": the analysis window needs --to > --from (or output.spin_up)");
    double diameter = 0.0;
    if (H5Aexists(f, "structure_outer_diameter") > 0) {
      const hid_t a = H5Aopen(f, "structure_outer_diameter", H5P_DEFAULT);
      H5Aread(a, H5T_NATIVE_DOUBLE, &diameter);
      H5Aclose(a);
    }
    out.coefficient_scale = coefficient_scale(scene, diameter, out.coefficient_basis);
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  H5Fclose(f);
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
