#pragma once
// VTK XML output for ParaView through VTK's writers (compressed binary) and .pvd series files.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "brash/fem/mesh.h"

namespace brash::app {

// A ParaView collection: (time, file relative to the .pvd) entries.
void write_pvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& entries);

struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // n_points × components
};

// The shell mesh as triangles (.vtu) with point arrays (n_points × components) and cell arrays
// (n_triangles × components); `displacement` (3 per node) moves the points if given.
void write_shell_vtu(const std::filesystem::path& file, const fem::TriangleMesh& mesh,
                     const std::vector<PointArray>& arrays, const std::vector<PointArray>& cell_arrays = {},
                     const std::vector<double>* displacement = nullptr);

// Particles as vertices (.vtu): positions and point arrays.
void write_points_vtu(const std::filesystem::path& file, const std::vector<double>& xyz,
                      const std::vector<PointArray>& arrays);

// Line cells between points (bonds): `lines` index the points; arrays per line.
void write_lines_vtu(const std::filesystem::path& file, const std::vector<double>& xyz,
                     const std::vector<std::array<int, 2>>& lines,
                     const std::vector<PointArray>& cell_arrays);

// A growing ParaView series: each added frame rewrites the .pvd, so a stopped run leaves a valid one.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path file) : file_(std::move(file)) {}
  void add(double time, const std::string& relative_file) {
    entries_.emplace_back(time, relative_file);
    write_pvd(file_, entries_);
  }
  // After a restart: the frames written up to the checkpoint (the .pvd is rewritten at the next add).
  void reset(std::vector<std::pair<double, std::string>> entries) { entries_ = std::move(entries); }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

 private:
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace brash::app
