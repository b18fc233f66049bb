#pragma once
// Triangle mesh of a shell mid-surface with named physical groups, and its gmsh import and
// generation (the one place fem/ touches files: through gmsh's C++ API).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace brash::fem {

struct PhysicalGroup {
  std::string name;
  int dim = 2;                 // 0 points, 1 curves, 2 surfaces
  std::vector<int> nodes;      // node indices, ascending
  std::vector<int> triangles;  // triangle indices (dim 2 groups)
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 3>> triangles;
  std::vector<PhysicalGroup> groups;

  const PhysicalGroup* group(const std::string& name) const;
  std::vector<std::string> group_names() const;
};

struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a gmsh .msh file: 3-node triangles only (other 2-D elements are an error), physical groups
// with their names. Throws MeshError naming the file and what is wrong.
TriangleMesh read_gmsh(const std::string& path);

// The mid-surface of a cylinder, axis along z through the origin: diameter D − T (D outer, T wall),
// height H from z = base_z, structured (equal rings), about `elements` triangles; groups `base`,
// `top` (curves), `wall` (surface) and, with band > 0, `waterline` (the surface strip
// |z − waterline_z| ≤ band/2, meshed at half the axial spacing). Written to `msh_path` if not empty.
struct CylinderMeshSpec {
  double outer_diameter = 0.0;
  double thickness = 0.0;
  double height = 0.0;
  double base_z = 0.0;
  int elements = 0;
  double waterline_band = 0.0;
  double waterline_z = 0.0;
};
TriangleMesh make_cylinder_mesh(const CylinderMeshSpec& spec, const std::string& msh_path = "");

}  // namespace brash::fem
