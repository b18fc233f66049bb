// `brash stats DIR/history.h5 [--from T]`: ice-load statistics of a finished run (PHYSICS.md §4).
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include "commands.h"
#include "errors.h"
#include "statistics.h"

namespace brash::app {
namespace {

std::vector<double> read(hid_t f, const std::string& file, const char* name, std::size_t& rows, std::size_t& cols) {
  if (H5Lexists(f, "/ice_load", H5P_DEFAULT) <= 0 && std::string(name).rfind("/ice_load", 0) == 0) {
    throw InputError(file + ": no /ice_load datasets (the run had no structure)");
  }
  const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
  if (ds < 0) throw InputError(file + ": no dataset " + name);
  const hid_t sp = H5Dget_space(ds);
  hsize_t dims[3] = {0, 1, 1};
  const int rank = H5Sget_simple_extent_dims(sp, dims, nullptr);
  rows = dims[0];
  cols = rank > 1 ? dims[1] : 1;
  std::vector<double> v(rows * cols);
  if (!v.empty()) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(sp);
  H5Dclose(ds);
  return v;
}

double spin_up_of(hid_t f) {
  // The resolved scene in the root attribute `scene` holds output.spin_up.
  if (H5Aexists(f, "scene") <= 0) return 0.0;
  const hid_t a = H5Aopen(f, "scene", H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(a, type, text.data());
  H5Tclose(type);
  H5Aclose(a);
  const std::size_t p = text.find("spin_up = ");
  return p == std::string::npos ? 0.0 : std::stod(text.substr(p + 10));
}

}  // namespace

int stats_command(const StatsOptions& o) {
  const std::string file = o.history.string();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(file + ": cannot open as an HDF5 history file");
  std::size_t n = 0, c = 0, n2 = 0, c2 = 0, n3 = 0, c3 = 0;
  std::vector<double> t, avg, mx;
  try {
    t = read(f, file, "/time", n, c);
    avg = read(f, file, "/ice_load/force", n2, c2);
    mx = read(f, file, "/ice_load/force_max", n3, c3);
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  const double from = o.from >= 0.0 ? o.from : spin_up_of(f);
  H5Fclose(f);
  const std::size_t rows = std::min({n, n2, n3});
  std::printf("ice load statistics of %s after t = %.6g s (%s); history interval %.6g s\n", file.c_str(), from,
              o.from >= 0.0 ? "--from" : "output.spin_up", rows > 1 ? t[1] - t[0] : (rows ? t[0] : 0.0));
  std::printf("%10s %14s %14s %14s %8s\n", "direction", "mean (N)", "significant (N)", "maximum (N)", "peaks");
  const char* names[3] = {"x", "y", "z"};
  bool empty = false;
  for (int d = 0; d < 3; ++d) {
    std::vector<double> tv(t.begin(), t.begin() + std::ptrdiff_t(rows)), a(rows), m(rows);
    for (std::size_t k = 0; k < rows; ++k) {
      a[k] = avg[3 * k + d];
      m[k] = mx[3 * k + d];
    }
    const LoadStatistics s = load_statistics(tv, a, m, from);
    empty = s.n_samples == 0;
    std::printf("%10s %14.6g %14.6g %14.6g %8d\n", names[d], s.mean, s.significant, s.maximum, s.n_peaks);
  }
  if (empty) std::cerr << "brash: warning: the analysis window after t = " << from << " s is empty\n";
  return 0;
}

}  // namespace brash::app
