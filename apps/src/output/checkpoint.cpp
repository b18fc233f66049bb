#include "brash/app/output/checkpoint.h"

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "brash/app/errors.h"

namespace brash::app {
namespace {

template <class T>
void exchange(bool loading, std::map<std::string, std::vector<T>>& store, const std::string& name,
              std::vector<T>& v) {
  if (!loading) {
    store[name] = v;
    return;
  }
  const auto it = store.find(name);
  if (it == store.end())
    throw std::runtime_error("checkpoint: no state '" + name + "' (written by another version?)");
  v = it->second;
}

void string_attribute(hid_t obj, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, value.empty() ? "" : value.data());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

std::string read_string_attribute(hid_t obj, const char* name) {
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  if (attr < 0) throw std::runtime_error(std::string("attribute ") + name + " missing");
  const hid_t type = H5Aget_type(attr);
  std::string s(H5Tget_size(type), '\0');
  H5Aread(attr, type, s.data());
  H5Tclose(type);
  H5Aclose(attr);
  s.resize(std::strlen(s.c_str()));
  return s;
}

template <class T>
void scalar_attribute(hid_t obj, const char* name, hid_t type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, &value);
  H5Aclose(attr);
  H5Sclose(space);
}

template <class T>
T read_scalar_attribute(hid_t obj, const char* name, hid_t type) {
  T value{};
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  if (attr < 0) throw std::runtime_error(std::string("attribute ") + name + " missing");
  H5Aread(attr, type, &value);
  H5Aclose(attr);
  return value;
}

template <class T>
void write_array(hid_t group, const std::string& name, hid_t file_type, hid_t mem_type,
                 const std::vector<T>& v, hid_t lcpl) {
  const hsize_t n = v.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t d = H5Dcreate2(group, name.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("creating " + name);
  if (n > 0 && H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw std::runtime_error("writing " + name);
  H5Dclose(d);
  H5Sclose(space);
}

struct Collected {
  MemoryArchive* archive;
  herr_t status = 0;
};

herr_t collect(hid_t group, const char* name, const H5O_info_t* info, void* data) {
  auto* c = static_cast<Collected*>(data);
  if (info->type != H5O_TYPE_DATASET) return 0;
  const hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const hid_t type = H5Dget_type(d);
  const bool is_float = H5Tget_class(type) == H5T_FLOAT;
  herr_t st = 0;
  if (is_float) {
    std::vector<double>& v = c->archive->doubles_[name];
    v.resize(std::size_t(n));
    if (n > 0) st = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  } else {
    std::vector<std::int64_t>& v = c->archive->integers_[name];
    v.resize(std::size_t(n));
    if (n > 0) st = H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(d);
  if (st < 0) c->status = st;
  return st < 0 ? -1 : 0;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "\n";
  return s;
}

}  // namespace

void MemoryArchive::doubles(const std::string& name, std::vector<double>& values) {
  exchange(loading_, doubles_, name, values);
}
void MemoryArchive::integers(const std::string& name, std::vector<std::int64_t>& values) {
  exchange(loading_, integers_, name, values);
}

void write_checkpoint(const std::filesystem::path& file, const RunIdentity& id, const MemoryArchive& state) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  const hid_t f = H5Fcreate(tmp.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0)
    throw InputError(tmp.string() + ": cannot create the checkpoint file (is the directory writable?)");
  try {
    string_attribute(f, "format", "brash checkpoint 1");
    string_attribute(f, "scene_file", id.scene.string());
    string_attribute(f, "overrides", join(id.overrides));
    string_attribute(f, "output_dir", id.output_dir.string());
    string_attribute(f, "resolved_scene", id.resolved_scene);
    scalar_attribute(f, "force_dt", H5T_NATIVE_INT64, std::int64_t(id.force_dt ? 1 : 0));
    scalar_attribute(f, "time", H5T_NATIVE_DOUBLE, id.time);
    scalar_attribute(f, "step", H5T_NATIVE_INT64, id.step);
    scalar_attribute(f, "wall_time", H5T_NATIVE_DOUBLE, id.wall_time);
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    const hid_t g = H5Gcreate2(f, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const auto& [name, v] : state.doubles_)
      write_array(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, lcpl);
    for (const auto& [name, v] : state.integers_)
      write_array(g, name, H5T_STD_I64LE, H5T_NATIVE_INT64, v, lcpl);
    H5Gclose(g);
    H5Pclose(lcpl);
  } catch (const std::exception& e) {
    H5Fclose(f);
    throw InputError(tmp.string() + ": writing the checkpoint failed (" + e.what() + ")");
  }
  if (H5Fclose(f) < 0) throw InputError(tmp.string() + ": closing the checkpoint failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw InputError(file.string() + ": cannot rename the checkpoint into place (" + ec.message() + ")");
}

namespace {

// The run's identity: the file's attributes (throws std::runtime_error where one is missing).
void read_identity(hid_t f, RunIdentity& id) {
  if (read_string_attribute(f, "format") != "brash checkpoint 1") throw std::runtime_error("unknown format");
  id.scene = read_string_attribute(f, "scene_file");
  std::istringstream ov(read_string_attribute(f, "overrides"));
  id.overrides.clear();
  for (std::string line; std::getline(ov, line);)
    if (!line.empty()) id.overrides.push_back(line);
  id.output_dir = read_string_attribute(f, "output_dir");
  id.resolved_scene = read_string_attribute(f, "resolved_scene");
  id.force_dt = read_scalar_attribute<std::int64_t>(f, "force_dt", H5T_NATIVE_INT64) != 0;
  id.time = read_scalar_attribute<double>(f, "time", H5T_NATIVE_DOUBLE);
  id.step = read_scalar_attribute<std::int64_t>(f, "step", H5T_NATIVE_INT64);
  // Checkpoints written before the attribute existed: the earlier parts' wall time is unknown.
  id.wall_time = H5Aexists(f, "wall_time") > 0
                     ? read_scalar_attribute<double>(f, "wall_time", H5T_NATIVE_DOUBLE)
                     : std::nan("");
}

hid_t open_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": no such checkpoint file");
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(file.string() + ": not a readable HDF5 checkpoint");
  return f;
}

}  // namespace

RunIdentity read_checkpoint_identity(const std::filesystem::path& file) {
  const hid_t f = open_checkpoint(file);
  RunIdentity id;
  try {
    read_identity(f, id);
  } catch (const std::exception& e) {
    H5Fclose(f);
    throw InputError(file.string() + ": not a brash checkpoint (" + e.what() + ")");
  }
  H5Fclose(f);
  return id;
}

MemoryArchive read_checkpoint(const std::filesystem::path& file, RunIdentity& id) {
  const hid_t f = open_checkpoint(file);
  MemoryArchive a;
  try {
    read_identity(f, id);
    const hid_t g = H5Gopen2(f, "state", H5P_DEFAULT);
    if (g < 0) throw std::runtime_error("group /state missing");
    Collected c{&a};
    const herr_t st = H5Ovisit2(g, H5_INDEX_NAME, H5_ITER_NATIVE, collect, &c, H5O_INFO_BASIC);
    H5Gclose(g);
    if (st < 0 || c.status < 0) throw std::runtime_error("reading the state failed");
  } catch (const std::exception& e) {
    H5Fclose(f);
    throw InputError(file.string() + ": not a brash checkpoint (" + e.what() + ")");
  }
  H5Fclose(f);
  a.set_loading(true);
  return a;
}

}  // namespace brash::app
