#pragma once
// history.h5 (docs/design/INTERFACE.md "Outputs"): float64 series that grow by one row per sample,
// each with a `units` attribute, written in SWMR mode; rows are buffered and flushed at most every
// 0.5 s of wall time (and at close), so a reader can follow the run and a killed run leaves a
// readable file. Series are declared first (each subsystem its own, history_sections.h) and
// appended by the handle their declaration returned.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "brash/app/output/h5.h"

namespace brash::app {

struct RootAttributes {
  std::string version;
  std::string scene;  // resolved TOML
  double dt = 0.0;
  std::int64_t n_particles = 0;
  std::int64_t n_bonds = 0;
  double structure_diameter = 0.0;  // m, outer diameter of the structure (0: none)
  // What the load statistics need (docs/design/PHYSICS.md §4), so `brash stats` reads typed
  // attributes rather than the scene text: output.spin_up, statistics.peak_threshold, and the first ice body's density and
  // thickness and its drive speed with where it came from (0 where the scene has none).
  double spin_up = 0.0;
  double peak_threshold = 0.0;  // statistics.peak_threshold
  double ice_density = 0.0, ice_thickness = 0.0, drive_speed = 0.0;
  std::string drive_basis;
};

// The handle of one declared series.
struct SeriesId {
  std::size_t index = 0;
};

class HistoryWriter {
 public:
  // A series: dataset path, units, and the shape of one row (empty for a scalar series).
  struct Series {
    std::string path;
    std::string units;
    std::vector<hsize_t> row_shape;
  };

  HistoryWriter() = default;
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  // Flushes what is buffered (errors ignored: a failed write has been reported already).
  ~HistoryWriter();

  // Declares a series (before create or reopen).
  SeriesId add(Series s);
  // Fixed one-dimensional datasets written once at creation (e.g. /waterline/sector_angle).
  void add_fixed(std::string path, std::string units, std::vector<double> values);
  void add_fixed(std::string path, std::string units, std::vector<std::int64_t> values);
  void add_fixed(std::string path, std::vector<std::string> values);

  // A new history: the declared series, the fixed datasets and the root attributes.
  void create(const std::filesystem::path& file, const RootAttributes& attrs);
  // Restart: reopens an existing history.h5 whose series are the declared ones, cuts each back to
  // `rows[k]` rows (the checkpoint's), and continues appending.
  void reopen(const std::filesystem::path& file, const std::vector<std::int64_t>& rows);

  // Appends one row; values has the row's size.
  void append(SeriesId s, const double* values);
  // Ends a sample: flushes when 0.5 s of wall time have passed since the last flush.
  void end_sample();
  void flush();
  // Rows appended since the last flush.
  bool buffered() const;
  // Rows of each series so far (written and buffered), in declaration order.
  std::vector<std::int64_t> rows() const;
  // Flushes, closes, and records the wall time in the root attributes.
  void close(double wall_time);
  const std::filesystem::path& path() const { return path_; }

 private:
  void reserve(std::uint64_t bytes);
  struct Set {
    Series series;
    std::size_t row_size = 1;
    h5::Dataset dataset;
    std::vector<double> buffer;
    hsize_t rows_written = 0;
  };
  struct Fixed {
    std::string path, units;
    std::vector<double> values;
    std::vector<std::int64_t> integers;
    std::vector<std::string> strings;
    int kind = 0;  // 0 doubles, 1 integers, 2 strings
  };
  std::filesystem::path path_;
  h5::File file_;
  std::vector<Set> sets_;  // after file_: closed before it
  std::vector<Fixed> fixed_;
  std::chrono::steady_clock::time_point last_flush_;
  std::uint64_t reserved_ = 0;  // bytes of the file known to be allocated on disk
};

}  // namespace brash::app
