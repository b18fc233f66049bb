#include "brash/app/output/history_writer.h"

#include <algorithm>
#include <stdexcept>

#include "brash/app/errors.h"

namespace brash::app {
namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

void string_attribute(hid_t obj, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, type, value.empty() ? "" : value.data()), std::string("writing attribute ") + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

template <class T>
void scalar_attribute(hid_t obj, const char* name, hid_t type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, type, &value), std::string("writing attribute ") + name);
  H5Aclose(attr);
  H5Sclose(space);
}

}  // namespace

HistoryWriter::HistoryWriter(const std::filesystem::path& file, const RootAttributes& attrs,
                             std::vector<Series> series, const std::vector<std::int64_t>& monitor_ids,
                             const std::vector<std::string>& monitor_names, const std::vector<Fixed>& fixed)
    : path_(file) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  file_ = H5Fcreate(file.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file_ < 0)
    throw InputError(file.string() + ": cannot create the history file (is the directory writable?)");

  string_attribute(file_, "version", attrs.version);
  string_attribute(file_, "scene", attrs.scene);
  scalar_attribute(file_, "dt", H5T_NATIVE_DOUBLE, attrs.dt);
  scalar_attribute(file_, "n_particles", H5T_NATIVE_INT64, attrs.n_particles);
  scalar_attribute(file_, "n_bonds", H5T_NATIVE_INT64, attrs.n_bonds);
  if (attrs.structure_diameter > 0.0)
    scalar_attribute(file_, "structure_outer_diameter", H5T_NATIVE_DOUBLE, attrs.structure_diameter);
  scalar_attribute(file_, "wall_time", H5T_NATIVE_DOUBLE, 0.0);

  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  for (const Series& s : series) {
    Dataset d;
    d.row_shape = s.row_shape;
    for (hsize_t e : s.row_shape) d.row_size *= e;
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED},
        chunk{std::max<hsize_t>(1, 4096 / std::max<std::size_t>(1, d.row_size))};
    for (hsize_t e : s.row_shape) {
      dims.push_back(e);
      maxdims.push_back(e);
      chunk.push_back(e);
    }
    const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), maxdims.data());
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, int(chunk.size()), chunk.data());
    d.id = H5Dcreate2(file_, s.path.c_str(), H5T_IEEE_F64LE, space, lcpl, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    if (d.id < 0) throw std::runtime_error("HDF5: creating " + s.path + " failed");
    string_attribute(d.id, "units", s.units);
    sets_.push_back(std::move(d));
  }
  // Fixed one-dimensional datasets (written once, before SWMR starts).
  auto write_fixed = [&](const char* path, hid_t file_type, hid_t memory_type, hsize_t n, const void* data,
                         const char* units = "1") {
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t id = H5Dcreate2(file_, path, file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    check(H5Dwrite(id, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), std::string("writing ") + path);
    string_attribute(id, "units", units);
    H5Dclose(id);
    H5Sclose(space);
  };
  if (!monitor_ids.empty())
    write_fixed("/particles/id", H5T_STD_I64LE, H5T_NATIVE_INT64, monitor_ids.size(), monitor_ids.data());
  if (!monitor_names.empty()) {
    std::size_t len = 1;
    for (const std::string& n : monitor_names) len = std::max(len, n.size());
    std::vector<char> buf(len * monitor_names.size(), '\0');
    for (std::size_t k = 0; k < monitor_names.size(); ++k)
      std::copy(monitor_names[k].begin(), monitor_names[k].end(), buf.begin() + std::ptrdiff_t(k * len));
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, len);
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    write_fixed("/structure/monitor_names", type, type, monitor_names.size(), buf.data());
    H5Tclose(type);
  }
  for (const Fixed& f : fixed)
    write_fixed(f.path.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.values.size(), f.values.data(),
                f.units.c_str());
  H5Pclose(lcpl);
  check(H5Fstart_swmr_write(file_), "starting SWMR write mode");
  last_flush_ = std::chrono::steady_clock::now();
}

HistoryWriter::HistoryWriter(const std::filesystem::path& file, std::vector<Series> series,
                             const std::vector<std::int64_t>& rows)
    : path_(file) {
  if (rows.size() != series.size())
    throw InputError(file.string() + ": the checkpoint's history layout does not match this scene's");
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  file_ = H5Fopen(file.string().c_str(), H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (file_ < 0) {
    throw InputError(file.string() +
                     ": cannot reopen the history file to continue it (missing, or left open by a "
                     "killed run: `h5clear -s -i " +
                     file.string() + "` clears the mark and restores the end of the file)");
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    Dataset d;
    d.row_shape = series[k].row_shape;
    for (hsize_t e : d.row_shape) d.row_size *= e;
    d.id = H5Dopen2(file_, series[k].path.c_str(), H5P_DEFAULT);
    if (d.id < 0)
      throw InputError(file.string() + ": " + series[k].path + ": missing; cannot continue this history");
    const hid_t space = H5Dget_space(d.id);
    std::vector<hsize_t> dims(std::size_t(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    if (dims.empty() || dims[0] < hsize_t(rows[k])) {
      throw InputError(file.string() + ": " + series[k].path +
                       " holds fewer rows than the checkpoint recorded; the "
                       "history does not belong to this checkpoint");
    }
    dims[0] = hsize_t(rows[k]);  // cut back to the checkpoint
    if (H5Dset_extent(d.id, dims.data()) < 0) {
      throw InputError(
          file.string() + ": " + series[k].path +
          ": cutting it back to the checkpoint failed; a run "
          "killed while writing leaves the file's recorded end short of its data, and `h5clear -s -i " +
          file.string() + "` restores it");
    }
    d.rows_written = hsize_t(rows[k]);
    sets_.push_back(std::move(d));
  }
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flushing the cut history");
  check(H5Fstart_swmr_write(file_), "starting SWMR write mode");
  last_flush_ = std::chrono::steady_clock::now();
}

std::vector<std::int64_t> HistoryWriter::rows() const {
  std::vector<std::int64_t> r;
  for (const Dataset& d : sets_) r.push_back(std::int64_t(d.rows_written + d.buffer.size() / d.row_size));
  return r;
}

HistoryWriter::~HistoryWriter() {
  if (file_ >= 0) {
    try {
      flush();
    } catch (...) {
    }
    for (Dataset& d : sets_) H5Dclose(d.id);
    H5Fclose(file_);
  }
}

void HistoryWriter::append(std::size_t index, const double* values) {
  Dataset& d = sets_[index];
  d.buffer.insert(d.buffer.end(), values, values + d.row_size);
}

void HistoryWriter::end_sample() {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= 0.5) flush();
}

void HistoryWriter::flush() {
  for (Dataset& d : sets_) {
    const hsize_t rows = d.buffer.size() / d.row_size;
    if (rows == 0) continue;
    std::vector<hsize_t> dims{d.rows_written + rows}, start{d.rows_written}, count{rows};
    for (hsize_t e : d.row_shape) {
      dims.push_back(e);
      start.push_back(0);
      count.push_back(e);
    }
    check(H5Dset_extent(d.id, dims.data()), "extending a dataset");
    const hid_t fspace = H5Dget_space(d.id);
    H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    const hid_t mspace = H5Screate_simple(int(count.size()), count.data(), nullptr);
    check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, d.buffer.data()), "writing rows");
    H5Sclose(mspace);
    H5Sclose(fspace);
    check(H5Dflush(d.id), "flushing a dataset");
    d.rows_written += rows;
    d.buffer.clear();
  }
  last_flush_ = std::chrono::steady_clock::now();
}

void HistoryWriter::close(double wall_time) {
  flush();
  for (Dataset& d : sets_) H5Dclose(d.id);
  sets_.clear();
  H5Fclose(file_);
  file_ = -1;
  // Attributes cannot change in SWMR mode: reopen once to record the wall time.
  const hid_t f = H5Fopen(path_.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("HDF5: reopening " + path_.string() + " failed");
  const hid_t attr = H5Aopen(f, "wall_time", H5P_DEFAULT);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &wall_time), "writing wall_time");
  H5Aclose(attr);
  H5Fclose(f);
}

}  // namespace brash::app
