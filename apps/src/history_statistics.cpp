#include "history_statistics.h"

#include <hdf5.h>
#include <toml++/toml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "errors.h"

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

// output.spin_up of the resolved scene in the root attribute `scene` (0 if absent).
double stored_spin_up(hid_t f) {
  if (H5Aexists(f, "scene") <= 0) return 0.0;
  const hid_t a = H5Aopen(f, "scene", H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(a, type, text.data());
  H5Tclose(type);
  H5Aclose(a);
  try {
    const toml::table scene = toml::parse(text.c_str());
    return scene["output"]["spin_up"].value_or(0.0);
  } catch (const toml::parse_error&) {
    return 0.0;
  }
}

}  // namespace

RunLoadStatistics history_load_statistics(const std::filesystem::path& history, std::optional<double> from) {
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
    out.from = from ? *from : stored_spin_up(f);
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
    out.direction[std::size_t(d)] = load_statistics(t, a, m, out.from);
  }
  return out;
}

}  // namespace brash::app
