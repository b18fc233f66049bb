#pragma once
// history.h5 (docs/design/INTERFACE.md "Outputs"): float64 series that grow by one row per sample, each with a
// `units` attribute, written in SWMR mode; rows are buffered and flushed at most every 0.5 s of wall
// time (and at close), so a reader can follow the run and a killed run leaves a readable file.
#include <hdf5.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace brash::app {

struct RootAttributes {
  std::string version;
  std::string scene;  // resolved TOML
  double dt = 0.0;
  std::int64_t n_particles = 0;
  std::int64_t n_bonds = 0;
  double structure_diameter = 0.0;  // m, outer diameter of the structure (0: none)
};

class HistoryWriter {
 public:
  // A series: dataset path, units, and the shape of one row (empty for a scalar series).
  struct Series {
    std::string path;
    std::string units;
    std::vector<hsize_t> row_shape;
  };

  // A fixed one-dimensional float64 dataset written once (e.g. /waterline/sector_angle).
  struct Fixed {
    std::string path, units;
    std::vector<double> values;
  };
  HistoryWriter(const std::filesystem::path& file, const RootAttributes& attrs, std::vector<Series> series,
                const std::vector<std::int64_t>& monitor_ids,
                const std::vector<std::string>& monitor_names = {}, const std::vector<Fixed>& fixed = {});
  // Restart: reopens an existing history.h5 whose series are `series`, cuts each back to
  // `rows[k]` rows (the checkpoint's), and continues appending.
  HistoryWriter(const std::filesystem::path& file, std::vector<Series> series,
                const std::vector<std::int64_t>& rows);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // Appends one row to series `index`; values has the row's size.
  void append(std::size_t index, const double* values);
  // Ends a sample: flushes when 0.5 s of wall time have passed since the last flush.
  void end_sample();
  void flush();
  std::size_t n_series() const { return sets_.size(); }
  // Rows of each series so far (written and buffered).
  std::vector<std::int64_t> rows() const;
  // Flushes, closes, and records the wall time in the root attributes.
  void close(double wall_time);

 private:
  struct Dataset {
    hid_t id = -1;
    std::size_t row_size = 1;
    std::vector<hsize_t> row_shape;
    std::vector<double> buffer;
    hsize_t rows_written = 0;
  };
  std::filesystem::path path_;
  hid_t file_ = -1;
  std::vector<Dataset> sets_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace brash::app
