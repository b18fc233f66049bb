#pragma once
// The one HDF5 layer of brash: files, datasets and attributes as RAII objects over the HDF5 C
// library (used by history.h5, checkpoints, modes.h5, the statistics and the tests).
//
// Every failing call throws h5::Error naming the file, the object and the operation; the library's
// own error stack is never printed (it is switched off once). Writers make room on disk before the
// library writes (HistoryWriter::reserve), so a full disk fails before HDF5 touches the file, which
// then closes cleanly with what earlier flushes wrote.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace brash::h5 {

struct Error : std::runtime_error {
  Error(std::string file, const std::string& what)
      : std::runtime_error(file + ": " + what), file_name(std::move(file)) {}
  std::string file_name;
};

// An owned HDF5 identifier, closed by its close function; move-only.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id() = default;
  Id(hid_t id, Closer close) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns the close call's status (0 when nothing was open).
  herr_t reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Common to files and datasets: attributes.
class Object {
 public:
  bool has_attribute(const std::string& name) const;
  void set_attribute(const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, double value);
  void set_attribute(const std::string& name, std::int64_t value);
  // Overwrites an existing scalar attribute (created with set_attribute).
  void update_attribute(const std::string& name, double value);
  std::string string_attribute(const std::string& name) const;
  double double_attribute(const std::string& name) const;
  std::int64_t int_attribute(const std::string& name) const;
  hid_t id() const { return id_.get(); }
  const std::string& file_name() const { return file_; }

 protected:
  Object() = default;
  Object(Id id, std::string file, std::string path)
      : id_(std::move(id)), file_(std::move(file)), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const;
  Id id_;
  std::string file_;  // the file's name, for messages
  std::string path_;  // the object's path in the file ("/" for the file)
};

class Dataset : public Object {
 public:
  Dataset() = default;
  std::vector<hsize_t> shape() const;
  std::size_t size() const;  // number of elements
  bool is_float() const;
  std::vector<double> read_doubles() const;
  std::vector<std::int64_t> read_integers() const;
  std::vector<std::string> read_strings() const;  // fixed-length string datasets
  void write(const double* values);               // the whole dataset
  // Growing datasets (first dimension unlimited): set the number of rows; write `rows` rows of
  // `values` starting at row `first`.
  void set_rows(hsize_t rows);
  void write_rows(hsize_t first, hsize_t rows, const double* values);
  void flush();

 private:
  friend class File;
  Dataset(Id id, std::string file, std::string path)
      : Object(std::move(id), std::move(file), std::move(path)) {}
};

class File : public Object {
 public:
  enum class Mode { read, read_write };
  File() = default;
  // Creates (truncates) `file`; `latest` selects the newest file format (needed for SWMR).
  static File create(const std::filesystem::path& file, bool latest = false);
  static File open(const std::filesystem::path& file, Mode mode = Mode::read, bool latest = false);
  bool exists(const std::string& path) const;  // a dataset or group at `path`
  Dataset dataset(const std::string& path) const;
  // A float64 dataset of `row_shape` rows, growing along its first dimension (chunked).
  Dataset create_series(const std::string& path, const std::vector<hsize_t>& row_shape);
  // Fixed one-dimensional datasets, written at once.
  Dataset write(const std::string& path, const std::vector<double>& values);
  Dataset write(const std::string& path, const std::vector<std::int64_t>& values);
  Dataset write(const std::string& path, const std::vector<std::string>& values);
  // A fixed float64 dataset of any shape, written at once (row-major `values`).
  Dataset write(const std::string& path, const std::vector<hsize_t>& dims, const double* values);
  // Every dataset under `group` (relative names), in name order.
  std::vector<std::string> datasets(const std::string& group = "/") const;
  // The file's size as the library records it (its end of allocation), bytes.
  std::uint64_t size() const;
  // HDF5's end of allocated space (EOA): where its next allocation begins, below size() when the
  // file was extended ahead of it.
  std::uint64_t end_of_allocation() const;
  void start_swmr();
  void flush();
  // Closes the file; throws if the close (the final flush) fails.
  void close();

 private:
  File(Id id, std::string file) : Object(std::move(id), std::move(file), "/") {}
};

// Switches off the library's error printing (idempotent; File::create and File::open call it).
void quiet();

}  // namespace brash::h5
