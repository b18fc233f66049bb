// `brash mesh cylinder …`: a cylinder mid-surface mesh through gmsh's API.
#include <cstdio>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"
#include "brash/fem/mesh.h"

namespace brash::app {

int mesh_cylinder_command(const MeshCylinderOptions& o) {
  fem::CylinderMeshSpec spec;
  spec.outer_diameter = o.outer_diameter;
  spec.thickness = o.thickness;
  spec.height = o.height;
  spec.base_z = o.base_z;
  spec.elements = o.elements;
  spec.waterline_band = o.waterline_band;
  spec.waterline_z = o.waterline_z;
  if (!(o.outer_diameter > 0)) throw InputError("--outer-diameter: expected a number > 0");
  if (!(o.thickness > 0 && o.thickness < o.outer_diameter))
    throw InputError("--thickness: expected 0 < T < D");
  if (!(o.height > 0)) throw InputError("--height: expected a number > 0");
  if (o.elements < 16) throw InputError("--elements: expected at least 16");
  if (o.waterline_band < 0) throw InputError("--waterline-band: expected a number ≥ 0");
  fem::TriangleMesh mesh;
  try {
    mesh = fem::make_cylinder_mesh(spec, o.output.string());
  } catch (const fem::MeshError& e) {
    throw InputError(e.what());
  }
  std::printf(
      "wrote %s: %zu nodes, %zu triangles, mid-surface diameter %.6g m; groups:", o.output.string().c_str(),
      mesh.nodes.size(), mesh.triangles.size(), o.outer_diameter - o.thickness);
  for (const auto& g : mesh.groups) std::printf(" %s (%zu nodes)", g.name.c_str(), g.nodes.size());
  std::printf("\n");
  return 0;
}

}  // namespace brash::app
