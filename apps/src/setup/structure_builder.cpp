#include "brash/app/setup/structure_builder.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "brash/app/errors.h"

namespace brash::app {
namespace {

fem::ShellMaterial shell_material(const Scene& scene, int index, const std::string& key) {
  const dem::Material& m = scene.materials[index];
  if (m.rigid) {
    throw InputError(scene.structure.where + ": " + key + ": material '" + m.name +
                     "' is rigid; the shell needs an elastic material (E, ν, ρ)");
  }
  return fem::ShellMaterial{m.youngs_modulus, m.poisson_ratio, m.density};
}

const fem::PhysicalGroup& group_of(const Scene& scene, const fem::TriangleMesh& mesh, const std::string& name,
                                   const std::string& key) {
  const fem::PhysicalGroup* g = mesh.group(name);
  if (!g) {
    std::string list;
    for (const std::string& n : mesh.group_names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError(scene.structure.where + ": " + key + ": the mesh has no group \"" + name +
                     "\" (it has " + list + ")");
  }
  return *g;
}

}  // namespace

namespace {

// The mesh: generated through gmsh's API or read from the scene's file.
fem::TriangleMesh structure_mesh(const StructureSpec& st) {
  fem::TriangleMesh mesh;
  try {
    if (st.cylinder) {
      fem::CylinderMeshSpec c;
      c.outer_diameter = st.cylinder_diameter;
      c.thickness = st.thickness;
      c.height = st.cylinder_height;
      c.base_z = st.cylinder_base_z;
      c.elements = st.cylinder_elements;
      mesh = fem::make_cylinder_mesh(c);
    } else {
      mesh = fem::read_gmsh(st.mesh.string());
    }
  } catch (const fem::MeshError& e) {
    throw InputError(std::string("structure.") + (st.cylinder ? "cylinder" : "mesh") + ": " + e.what());
  }
  return mesh;
}

// Sections per group, clamps, and springs and point masses shared by the group's nodes.
void apply_groups(const Scene& scene, fem::ShellModel& m) {
  const StructureSpec& st = scene.structure;
  for (std::size_t k = 0; k < st.regions.size(); ++k) {
    const std::string key = "structure.regions." + std::to_string(k);
    const fem::PhysicalGroup& g = group_of(scene, m.mesh(), st.regions[k].group, key + ".group");
    if (g.dim != 2)
      throw InputError(st.where + ": " + key + ".group: \"" + g.name + "\" is not a surface group");
    m.set_section(g.triangles, st.regions[k].thickness,
                  shell_material(scene, st.regions[k].material, key + ".material"));
  }
  for (const std::string& name : st.clamp)
    for (int n : group_of(scene, m.mesh(), name, "structure.clamp").nodes) m.fix_all(n);
  for (std::size_t k = 0; k < st.springs.size(); ++k) {
    const auto& nodes =
        group_of(scene, m.mesh(), st.springs[k].group, "structure.springs." + std::to_string(k) + ".group")
            .nodes;
    std::array<double, 6> share;
    for (int d = 0; d < 6; ++d) share[d] = st.springs[k].stiffness[d] / double(nodes.size());
    for (int n : nodes) m.add_spring(n, share);
  }
  for (std::size_t k = 0; k < st.point_masses.size(); ++k) {
    const auto& nodes = group_of(scene, m.mesh(), st.point_masses[k].group,
                                 "structure.point_masses." + std::to_string(k) + ".group")
                            .nodes;
    for (int n : nodes) m.add_point_mass(n, st.point_masses[k].mass / double(nodes.size()));
  }
}

// Reference z for moments: base_z, the cylinder's base, or the lowest z of group `base`.
double moment_reference_z(const StructureSpec& st, const fem::ShellModel& m) {
  if (st.base_z) return *st.base_z;
  if (st.cylinder) return st.cylinder_base_z;
  if (const fem::PhysicalGroup* g = m.mesh().group("base")) {
    double z = 1e300;
    for (int n : g->nodes) z = std::min(z, m.mesh().nodes[n].z());
    return z;
  }
  throw InputError(st.where + ": structure.base_z: the mesh has no group \"base\"; give base_z");
}

// Hydrodynamic added mass: ρ_w·C_a·πr² per submerged length outside and ρ_w·πr² inside (entrained
// water of a hollow pile): per unit wall area ρ_w(C_a + 1)·r/2 with r the nodal radius, lumped on
// the horizontal DOF of the nodes below the still water level by their tributary area.
void add_water_mass(const Scene& scene, fem::ShellModel& m) {
  const double ca = scene.water.settings.added_mass > 0.0 ? scene.water.settings.added_mass : 1.0;
  std::vector<double> area(m.mesh().nodes.size(), 0.0);
  for (const auto& tri : m.mesh().triangles) {
    const auto& p = m.mesh().nodes;
    const double a = 0.5 * (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).norm();
    for (int c : tri) area[c] += a / 3.0;
  }
  for (std::size_t n = 0; n < area.size(); ++n) {
    const auto& p = m.mesh().nodes[n];
    if (p.z() > scene.water.settings.level) continue;
    const double r = std::hypot(p.x(), p.y());
    m.add_horizontal_mass(int(n), scene.water.settings.density * (ca + 1.0) * 0.5 * r * area[n]);
  }
}

}  // namespace

BuiltStructure assemble_structure(const Scene& scene) {
  const StructureSpec& st = scene.structure;
  if (!st.present) throw InputError(scene.file.string() + ": [structure]: missing");
  // 1. The mesh and its material (a rigid structure needs no FEM: its material may be rigid; the
  //    mesh carries the contact surface).
  const fem::TriangleMesh mesh = structure_mesh(st);
  const bool rigid = st.model == StructureKind::rigid;
  const fem::ShellMaterial mat = rigid && scene.materials[st.material].rigid
                                     ? fem::ShellMaterial{1.0, 0.0, scene.materials[st.material].density}
                                     : shell_material(scene, st.material, "structure.material");
  BuiltStructure out;
  out.model = std::make_unique<fem::ShellModel>(mesh, st.thickness, mat);
  fem::ShellModel& m = *out.model;
  // 2. Groups, the moment reference, added mass; 3. assembled.
  apply_groups(scene, m);
  out.base_z = moment_reference_z(st, m);
  if (st.added_mass) add_water_mass(scene, m);
  if (rigid && scene.materials[st.material].rigid) return out;
  m.assemble(st.mass == "lumped" ? fem::MassKind::lumped : fem::MassKind::consistent);
  if (m.n_free() == 0) throw InputError(st.where + ": structure.clamp: every DOF is held");
  return out;
}

ModalResult structure_modes(const Scene& scene, const fem::ShellModel& m) {
  const StructureSpec& st = scene.structure;
  ModalResult r;
  const bool free = st.clamp.empty() && st.springs.empty();
  const int n = std::min(st.modes, m.n_free() - 1);
  // A free (unsupported) structure has rigid-body modes at zero: shift below them.
  double shift = 0.0;
  if (free) {
    const Eigen::VectorXd d = m.stiffness().diagonal().cwiseQuotient(m.mass().diagonal());
    shift = -1e-6 * d.maxCoeff();
  }
  try {
    r.modes = fem::lowest_modes(m.stiffness(), m.mass(), n, shift);
  } catch (const std::runtime_error& e) {
    throw InputError(st.where + ": [structure]: " + e.what() +
                     " (is the structure held by clamp or springs?)");
  }
  r.frequency = r.modes.frequency();
  r.damping_ratio = Eigen::VectorXd::Constant(n, st.damping_ratio);
  if (st.model == StructureKind::shell || st.model == StructureKind::rigid) {
    if (st.damping_frequencies) {
      r.f_a = (*st.damping_frequencies)[0];
      r.f_b = (*st.damping_frequencies)[1];
    } else {
      // f1 and the first mode of another shape (degenerate pairs count once: 1 % apart).
      int k0 = 0;
      while (k0 < n && r.frequency(k0) < 1e-6 * std::max(1.0, r.frequency(n - 1))) ++k0;  // skip rigid modes
      r.f_a = k0 < n ? r.frequency(k0) : 1.0;
      r.f_b = r.f_a;
      for (int k = k0 + 1; k < n; ++k)
        if (r.frequency(k) > 1.01 * r.f_a) {
          r.f_b = r.frequency(k);
          break;
        }
    }
    r.rayleigh = fem::rayleigh_damping(st.damping_ratio, r.f_a, r.f_b);
    for (int k = 0; k < n; ++k)
      r.damping_ratio(k) = r.frequency(k) > 0.0 ? r.rayleigh.ratio_at(r.frequency(k)) : 0.0;
  }
  return r;
}

}  // namespace brash::app
