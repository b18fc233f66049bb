#include "brash/app/output/history_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "brash/app/errors.h"

namespace brash::app {

HistoryWriter::~HistoryWriter() {
  if (file_.id() < 0) return;
  try {
    flush();
  } catch (...) {
  }
}

SeriesId HistoryWriter::add(Series s) {
  Set set;
  for (hsize_t e : s.row_shape) set.row_size *= std::size_t(e);
  set.series = std::move(s);
  sets_.push_back(std::move(set));
  return SeriesId{sets_.size() - 1};
}

void HistoryWriter::add_fixed(std::string path, std::string units, std::vector<double> values) {
  fixed_.push_back({std::move(path), std::move(units), std::move(values), {}, {}, 0});
}
void HistoryWriter::add_fixed(std::string path, std::string units, std::vector<std::int64_t> values) {
  fixed_.push_back({std::move(path), std::move(units), {}, std::move(values), {}, 1});
}
void HistoryWriter::add_fixed(std::string path, std::vector<std::string> values) {
  fixed_.push_back({std::move(path), "1", {}, {}, std::move(values), 2});
}

void HistoryWriter::create(const std::filesystem::path& file, const RootAttributes& attrs) {
  path_ = file;
  file_ = h5::File::create(file, true);
  file_.set_attribute("version", attrs.version);
  file_.set_attribute("scene", attrs.scene);
  file_.set_attribute("dt", attrs.dt);
  file_.set_attribute("n_particles", attrs.n_particles);
  file_.set_attribute("n_bonds", attrs.n_bonds);
  if (attrs.structure_diameter > 0.0)
    file_.set_attribute("structure_outer_diameter", attrs.structure_diameter);
  file_.set_attribute("wall_time", 0.0);
  file_.set_attribute("spin_up", attrs.spin_up);
  file_.set_attribute("peak_threshold", attrs.peak_threshold);
  file_.set_attribute("ice_density", attrs.ice_density);
  file_.set_attribute("ice_thickness", attrs.ice_thickness);
  file_.set_attribute("drive_speed", attrs.drive_speed);
  file_.set_attribute("drive_basis", attrs.drive_basis);
  for (Set& s : sets_) {
    s.dataset = file_.create_series(s.series.path, s.series.row_shape);
    s.dataset.set_attribute("units", s.series.units);
  }
  for (const Fixed& f : fixed_) {
    h5::Dataset d = f.kind == 0   ? file_.write(f.path, f.values)
                    : f.kind == 1 ? file_.write(f.path, f.integers)
                                  : file_.write(f.path, f.strings);
    d.set_attribute("units", f.units);
  }
  file_.start_swmr();
  last_flush_ = std::chrono::steady_clock::now();
}

void HistoryWriter::reopen(const std::filesystem::path& file, const std::vector<std::int64_t>& rows) {
  path_ = file;
  if (rows.size() != sets_.size())
    throw InputError(file.string() + ": the checkpoint's history layout does not match this scene's");
  try {
    file_ = h5::File::open(file, h5::File::Mode::read_write, true);
  } catch (const h5::Error&) {
    throw InputError(
        file.string() +
        ": cannot reopen the history file to continue it (missing, or left open by a killed run: "
        "`h5clear -s -i " +
        file.string() + "` clears the mark and restores the end of the file)");
  }
  for (std::size_t k = 0; k < sets_.size(); ++k) {
    Set& s = sets_[k];
    if (!file_.exists(s.series.path))
      throw InputError(file.string() + ": " + s.series.path + ": missing; cannot continue this history");
    s.dataset = file_.dataset(s.series.path);
    const std::vector<hsize_t> dims = s.dataset.shape();
    if (dims.empty() || dims[0] < hsize_t(rows[k])) {
      throw InputError(file.string() + ": " + s.series.path +
                       " holds fewer rows than the checkpoint recorded; the history does not belong to this "
                       "checkpoint");
    }
    try {
      s.dataset.set_rows(hsize_t(rows[k]));  // cut back to the checkpoint
    } catch (const h5::Error&) {
      throw InputError(
          file.string() + ": " + s.series.path +
          ": cutting it back to the checkpoint failed; a run killed while writing leaves the file's "
          "recorded end short of its data, and `h5clear -s -i " +
          file.string() + "` restores it");
    }
    s.rows_written = hsize_t(rows[k]);
  }
  file_.flush();
  file_.start_swmr();
  last_flush_ = std::chrono::steady_clock::now();
}

bool HistoryWriter::buffered() const {
  for (const Set& s : sets_)
    if (!s.buffer.empty()) return true;
  return false;
}

std::vector<std::int64_t> HistoryWriter::rows() const {
  std::vector<std::int64_t> r;
  for (const Set& s : sets_) r.push_back(std::int64_t(s.rows_written + s.buffer.size() / s.row_size));
  return r;
}

void HistoryWriter::append(SeriesId id, const double* values) {
  Set& s = sets_[id.index];
  s.buffer.insert(s.buffer.end(), values, values + s.row_size);
}

void HistoryWriter::end_sample() {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= 0.5) flush();
}

// Makes room on disk for `bytes` more beyond the file's current end before HDF5 writes them: a
// write that fails inside HDF5 (a full disk, a file-size limit) leaves a file whose recorded end
// lies beyond its data, which no reader opens. Failing here instead leaves the file as the last
// flush wrote it, closed cleanly by the caller.
//
// The room is counted from HDF5's end of allocated space, not from the file's size: the size
// includes what the last reservation added ahead, and counting from it grew the file by twice the
// flush on every flush while the run went on (HDF5 truncated it at the close).
void HistoryWriter::reserve(std::uint64_t bytes) {
  const std::uint64_t end = file_.end_of_allocation();
  if (end + bytes <= reserved_) return;
  const int fd = ::open(path_.string().c_str(), O_WRONLY);
  if (fd < 0)
    throw h5::Error(path_.string(), std::string("cannot open to extend it: ") + std::strerror(errno));
  // Twice the flush ahead, so most flushes need no reservation; where that much is not to be had,
  // this flush's room (the run stops only when even that is not).
  std::uint64_t target = end + 2 * bytes;
  int err = posix_fallocate(fd, 0, off_t(target));
  if (err != 0) {
    target = end + bytes;
    err = posix_fallocate(fd, 0, off_t(target));
  }
  ::close(fd);
  if (err != 0) {
    throw h5::Error(path_.string(), "no room for " + std::to_string(bytes) + " more bytes (" +
                                        std::strerror(err) + ": disk full or file-size limit)");
  }
  reserved_ = target;
}

void HistoryWriter::flush() {
  // Room for the rows, a new chunk per series and the metadata they add.
  std::uint64_t bytes = 256 * 1024;
  for (const Set& s : sets_)
    if (!s.buffer.empty()) bytes += 8 * (s.buffer.size() + std::max<std::size_t>(4096, s.row_size));
  if (bytes > 256 * 1024) reserve(bytes);
  for (Set& s : sets_) {
    const hsize_t rows = s.buffer.size() / s.row_size;
    if (rows == 0) continue;
    s.dataset.set_rows(s.rows_written + rows);
    s.dataset.write_rows(s.rows_written, rows, s.buffer.data());
    s.dataset.flush();
    s.rows_written += rows;
    s.buffer.clear();
  }
  last_flush_ = std::chrono::steady_clock::now();
}

void HistoryWriter::close(double wall_time) {
  if (file_.id() < 0) return;  // closed already
  // The datasets and the file are closed even when the last rows cannot be written, so the file
  // holds what earlier flushes wrote and opens for any reader.
  try {
    flush();
  } catch (...) {
    for (Set& s : sets_) s.dataset = h5::Dataset();
    file_ = h5::File();
    throw;
  }
  for (Set& s : sets_) s.dataset = h5::Dataset();
  file_.close();
  // Attributes cannot change in SWMR mode: reopen once to record the wall time.
  h5::File f = h5::File::open(path_, h5::File::Mode::read_write);
  f.update_attribute("wall_time", wall_time);
  f.close();
}

}  // namespace brash::app
