#include "brash/app/output/h5.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <mutex>

namespace brash::h5 {
namespace {

// Owned temporaries of one call (types, spaces, property lists).
Id type_id(hid_t id) { return Id(id, H5Tclose); }
Id space_id(hid_t id) { return Id(id, H5Sclose); }
Id plist_id(hid_t id) { return Id(id, H5Pclose); }

Id string_type(std::size_t size) {
  Id t = type_id(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), std::max<std::size_t>(1, size));
  H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  return t;
}

Id intermediate_groups() {
  Id lcpl = plist_id(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

Id file_access(bool latest) {
  Id fapl = plist_id(H5Pcreate(H5P_FILE_ACCESS));
  if (latest) H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  return fapl;
}

}  // namespace

void quiet() {
  static std::once_flag once;
  std::call_once(once, [] {
    H5open();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

herr_t Id::reset() {
  herr_t status = 0;
  if (id_ >= 0 && close_) status = close_(id_);
  id_ = H5I_INVALID_HID;
  return status;
}

// ---- attributes ----

void Object::fail(const std::string& what) const {
  throw Error(file_, (path_ == "/" || path_.empty() ? "" : path_ + ": ") + what);
}

bool Object::has_attribute(const std::string& name) const { return H5Aexists(id(), name.c_str()) > 0; }

void Object::set_attribute(const std::string& name, const std::string& value) {
  Id type = string_type(value.size());
  Id space = space_id(H5Screate(H5S_SCALAR));
  Id attr(H5Acreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), value.empty() ? "" : value.data()) < 0)
    fail("writing attribute " + name + " failed");
}

namespace {
template <class T>
void scalar_attribute(hid_t obj, const std::string& name, hid_t file_type, hid_t memory_type, T value,
                      bool create, const std::function<void(const std::string&)>& fail) {
  Id space = space_id(H5Screate(H5S_SCALAR));
  Id attr(create ? H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT)
                 : H5Aopen(obj, name.c_str(), H5P_DEFAULT),
          H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), memory_type, &value) < 0)
    fail("writing attribute " + name + " failed");
}
}  // namespace

void Object::set_attribute(const std::string& name, double value) {
  scalar_attribute(id(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value, true,
                   [this](const std::string& w) { fail(w); });
}

void Object::set_attribute(const std::string& name, std::int64_t value) {
  scalar_attribute(id(), name, H5T_STD_I64LE, H5T_NATIVE_INT64, value, true,
                   [this](const std::string& w) { fail(w); });
}

void Object::update_attribute(const std::string& name, double value) {
  scalar_attribute(id(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value, false,
                   [this](const std::string& w) { fail(w); });
}

std::string Object::string_attribute(const std::string& name) const {
  Id attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail("attribute " + name + " missing");
  Id type = type_id(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING) fail("attribute " + name + " is not a string");
  std::string s(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), s.data()) < 0) fail("reading attribute " + name + " failed");
  s.resize(std::strlen(s.c_str()));
  return s;
}

double Object::double_attribute(const std::string& name) const {
  Id attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  double v = 0.0;
  if (!attr.valid()) fail("attribute " + name + " missing");
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("reading attribute " + name + " failed");
  return v;
}

std::int64_t Object::int_attribute(const std::string& name) const {
  Id attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  std::int64_t v = 0;
  if (!attr.valid()) fail("attribute " + name + " missing");
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &v) < 0) fail("reading attribute " + name + " failed");
  return v;
}

// ---- datasets ----

std::vector<hsize_t> Dataset::shape() const {
  Id space = space_id(H5Dget_space(id()));
  const int n = H5Sget_simple_extent_ndims(space.get());
  if (n < 0) fail("reading the shape failed");
  std::vector<hsize_t> dims{};
  dims.resize(std::size_t(n));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::size_t Dataset::size() const {
  std::size_t n = 1;
  for (hsize_t d : shape()) n *= std::size_t(d);
  return n;
}

bool Dataset::is_float() const {
  Id type = type_id(H5Dget_type(id()));
  return H5Tget_class(type.get()) == H5T_FLOAT;
}

std::vector<double> Dataset::read_doubles() const {
  std::vector<double> v(size());
  if (!v.empty() && H5Dread(id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("reading failed (not a numeric dataset?)");
  return v;
}

std::vector<std::int64_t> Dataset::read_integers() const {
  std::vector<std::int64_t> v(size());
  if (!v.empty() && H5Dread(id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("reading failed (not a numeric dataset?)");
  return v;
}

std::vector<std::string> Dataset::read_strings() const {
  Id type = type_id(H5Dget_type(id()));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail("not a fixed-length string dataset");
  const std::size_t len = H5Tget_size(type.get()), n = size();
  std::vector<char> buf(len * n + 1, '\0');
  if (n > 0 && H5Dread(id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    fail("reading failed");
  std::vector<std::string> out;
  for (std::size_t k = 0; k < n; ++k) {
    std::string s(buf.data() + k * len, len);
    s.resize(std::strlen(s.c_str()));
    out.push_back(s);
  }
  return out;
}

void Dataset::write(const double* values) {
  if (H5Dwrite(id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) fail("writing failed");
}

void Dataset::set_rows(hsize_t rows) {
  std::vector<hsize_t> dims = shape();
  if (dims.empty()) fail("a scalar dataset has no rows");
  dims[0] = rows;
  if (H5Dset_extent(id(), dims.data()) < 0) fail("setting the number of rows failed");
}

void Dataset::write_rows(hsize_t first, hsize_t rows, const double* values) {
  std::vector<hsize_t> dims = shape(), start(dims.size(), 0), count = dims;
  if (dims.empty()) fail("a scalar dataset has no rows");
  start[0] = first;
  count[0] = rows;
  Id fspace = space_id(H5Dget_space(id()));
  if (H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0)
    fail("selecting rows failed");
  Id mspace = space_id(H5Screate_simple(int(count.size()), count.data(), nullptr));
  if (H5Dwrite(id(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, values) < 0)
    fail("writing rows failed");
}

void Dataset::flush() {
  if (H5Dflush(id()) < 0) fail("flushing failed");
}

// ---- files ----

File File::create(const std::filesystem::path& file, bool latest) {
  quiet();
  Id fapl = file_access(latest);
  Id f(H5Fcreate(file.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!f.valid()) throw Error(file.string(), "cannot create the file (is the directory writable?)");
  return File(std::move(f), file.string());
}

File File::open(const std::filesystem::path& file, Mode mode, bool latest) {
  quiet();
  Id fapl = file_access(latest);
  Id f(H5Fopen(file.string().c_str(), mode == Mode::read ? H5F_ACC_RDONLY : H5F_ACC_RDWR, fapl.get()),
       H5Fclose);
  if (!f.valid()) throw Error(file.string(), "cannot open as an HDF5 file");
  return File(std::move(f), file.string());
}

bool File::exists(const std::string& path) const {
  // Each component must exist for H5Lexists not to fail on the next.
  std::size_t pos = 0;
  while ((pos = path.find('/', pos + 1)) != std::string::npos) {
    if (H5Lexists(id(), path.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Lexists(id(), path.c_str(), H5P_DEFAULT) > 0;
}

Dataset File::dataset(const std::string& path) const {
  if (!exists(path)) throw Error(file_, "no dataset " + path);
  Id d(H5Dopen2(id(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) throw Error(file_, path + ": not a dataset");
  return Dataset(std::move(d), file_, path);
}

Dataset File::create_series(const std::string& path, const std::vector<hsize_t>& row_shape) {
  std::size_t row_size = 1;
  for (hsize_t e : row_shape) row_size *= std::size_t(e);
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED},
      chunk{std::max<hsize_t>(1, 4096 / std::max<std::size_t>(1, row_size))};
  for (hsize_t e : row_shape) {
    dims.push_back(e);
    maxdims.push_back(e);
    chunk.push_back(e);
  }
  Id space = space_id(H5Screate_simple(int(dims.size()), dims.data(), maxdims.data()));
  Id dcpl = plist_id(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data());
  Id lcpl = intermediate_groups();
  Id d(H5Dcreate2(id(), path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
       H5Dclose);
  if (!d.valid()) throw Error(file_, "creating " + path + " failed");
  return Dataset(std::move(d), file_, path);
}

namespace {
Id create_fixed(hid_t file, const std::string& name, const std::string& path, hid_t file_type, hsize_t n,
                hid_t memory_type, const void* data) {
  Id space = space_id(H5Screate_simple(1, &n, nullptr));
  Id lcpl = intermediate_groups();
  Id d(H5Dcreate2(file, path.c_str(), file_type, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
       H5Dclose);
  if (!d.valid()) throw Error(name, "creating " + path + " failed");
  if (n > 0 && H5Dwrite(d.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw Error(name, path + ": writing failed");
  return d;
}
}  // namespace

Dataset File::write(const std::string& path, const std::vector<double>& values) {
  return Dataset(
      create_fixed(id(), file_, path, H5T_IEEE_F64LE, values.size(), H5T_NATIVE_DOUBLE, values.data()), file_,
      path);
}

Dataset File::write(const std::string& path, const std::vector<std::int64_t>& values) {
  return Dataset(
      create_fixed(id(), file_, path, H5T_STD_I64LE, values.size(), H5T_NATIVE_INT64, values.data()), file_,
      path);
}

Dataset File::write(const std::string& path, const std::vector<std::string>& values) {
  std::size_t len = 1;
  for (const std::string& v : values) len = std::max(len, v.size());
  std::vector<char> buf(len * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    std::copy(values[k].begin(), values[k].end(), buf.begin() + std::ptrdiff_t(k * len));
  Id type = string_type(len);
  return Dataset(create_fixed(id(), file_, path, type.get(), values.size(), type.get(), buf.data()), file_,
                 path);
}

Dataset File::write(const std::string& path, const std::vector<hsize_t>& dims, const double* values) {
  Id space = space_id(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
  Id lcpl = intermediate_groups();
  Id d(H5Dcreate2(id(), path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
       H5Dclose);
  if (!d.valid()) throw Error(file_, "creating " + path + " failed");
  Dataset out(std::move(d), file_, path);
  out.write(values);
  return out;
}

namespace {
herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> File::datasets(const std::string& group) const {
  Id g(H5Gopen2(id(), group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) throw Error(file_, "no group " + group);
  std::vector<std::string> names;
  if (H5Ovisit2(g.get(), H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names, H5O_INFO_BASIC) < 0)
    throw Error(file_, "listing " + group + " failed");
  return names;
}

std::uint64_t File::size() const {
  hsize_t n = 0;
  if (H5Fget_filesize(id(), &n) < 0) fail("reading the file size failed");
  return n;
}

std::uint64_t File::end_of_allocation() const {
  haddr_t eoa = 0;
  if (H5Fget_eoa(id(), &eoa) < 0) fail("reading the end of allocated space failed");
  return std::uint64_t(eoa);
}

void File::start_swmr() {
  if (H5Fstart_swmr_write(id()) < 0) fail("starting SWMR write mode failed");
}

void File::flush() {
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) fail("flushing failed");
}

void File::close() {
  if (id_.reset() < 0) fail("closing failed");
}

}  // namespace brash::h5
