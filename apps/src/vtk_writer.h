#pragma once
// VTK XML output for ParaView through VTK's writers (compressed binary) and .pvd series files.
#include <filesystem>
#include <string>
#include <vector>

#include "brash/fem/mesh.h"

namespace brash::app {

struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // n_points × components
};

// The shell mesh as triangles (.vtu) with point arrays.
void write_shell_vtu(const std::filesystem::path& file, const fem::TriangleMesh& mesh,
                     const std::vector<PointArray>& arrays);

// A ParaView collection: (time, file relative to the .pvd) entries.
void write_pvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& entries);

}  // namespace brash::app
