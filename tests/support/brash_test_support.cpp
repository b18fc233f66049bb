#include "brash_test_support.h"

#include <hdf5.h>

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace brash::test {

CommandResult run_brash(const std::string& args) {
  const std::string cmd = std::string(BRASH_EXECUTABLE) + " " + args + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(BRASH_TEST_WORK_DIR) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

std::filesystem::path scenes_dir() { return std::filesystem::path(BRASH_SOURCE_DIR) / "apps" / "scenes"; }

Dataset read_dataset(const std::filesystem::path& file, const std::string& name) {
  Dataset d;
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file.string());
  const hid_t ds = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (ds < 0) {
    H5Fclose(f);
    throw std::runtime_error("no dataset " + name + " in " + file.string());
  }
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::size_t(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::size_t total = 1;
  for (hsize_t e : dims) {
    d.dims.push_back(e);
    total *= e;
  }
  d.values.resize(total);
  if (total > 0) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data());
  if (H5Aexists(ds, "units") > 0) {
    const hid_t a = H5Aopen(ds, "units", H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    std::string s(H5Tget_size(type), '\0');
    H5Aread(a, type, s.data());
    d.units = s.c_str();
    H5Tclose(type);
    H5Aclose(a);
  }
  H5Sclose(space);
  H5Dclose(ds);
  H5Fclose(f);
  return d;
}

bool is_float_dataset(const std::filesystem::path& file, const std::string& name) {
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t ds = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t type = H5Dget_type(ds);
  const bool is_float = H5Tget_class(type) == H5T_FLOAT;
  H5Tclose(type);
  H5Dclose(ds);
  H5Fclose(f);
  return is_float;
}

bool has_dataset(const std::filesystem::path& file, const std::string& name) {
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  bool ok = true;
  std::string prefix;
  for (std::size_t pos = 1; ok && pos <= name.size(); ++pos) {
    if (pos == name.size() || name[pos] == '/') {
      ok = H5Lexists(f, name.substr(0, pos).c_str(), H5P_DEFAULT) > 0;
    }
  }
  H5Fclose(f);
  return ok;
}

static herr_t collect(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET)
    static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
  return 0;
}

std::vector<std::string> dataset_names(const std::filesystem::path& file) {
  std::vector<std::string> names;
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file.string());
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, collect, &names, H5O_INFO_BASIC);
  H5Fclose(f);
  return names;
}

double read_double_attribute(const std::filesystem::path& file, const std::string& name) {
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t a = H5Aopen(f, name.c_str(), H5P_DEFAULT);
  double v = 0.0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Fclose(f);
  return v;
}

double crossing_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t k) {
  const double s = y[k - 1] / (y[k - 1] - y[k]);
  return t[k - 1] + s * (t[k] - t[k - 1]);
}

std::string first_non_finite(const std::filesystem::path& h5) {
  for (const std::string& name : dataset_names(h5)) {
    if (!is_float_dataset(h5, name)) continue;
    for (double v : read_dataset(h5, name).values)
      if (!std::isfinite(v)) return name;
  }
  return "";
}

double printed_dt_crit(const std::string& out) {
  const std::size_t at = out.find("dt_crit");
  if (at == std::string::npos) return std::nan("");
  const std::size_t num = out.find_first_of("0123456789", at);
  return num == std::string::npos ? std::nan("") : std::stod(out.substr(num));
}

}  // namespace brash::test
