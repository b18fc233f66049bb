// gmsh import and cylinder generation through gmsh's C++ API (gmsh 4.8, Debian 12).
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "brash/fem/mesh.h"
#include "msh_check.h"

namespace brash::fem {
namespace {

// gmsh keeps one global state: initialize and finalize around each use. gmsh::initialize sets the
// process's OpenMP thread count to its option General.NumThreads (1 by default), which silently made
// every run that reads or makes a mesh single-threaded; the count in force before is put back.
struct GmshSession {
  GmshSession() : threads_(max_threads()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    restore();
  }
  ~GmshSession() {
    gmsh::finalize();
    restore();
  }

 private:
  static int max_threads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
  }
  void restore() const {
#ifdef _OPENMP
    omp_set_num_threads(threads_);
#endif
  }
  int threads_;
};

// The current gmsh model as a TriangleMesh.
TriangleMesh extract(const std::string& what) {
  TriangleMesh mesh;
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  if (tags.empty()) throw MeshError(what + ": the mesh has no nodes");
  std::map<std::size_t, int> index;
  std::vector<std::size_t> order(tags.size());
  for (std::size_t k = 0; k < tags.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
  for (std::size_t k : order) {
    index[tags[k]] = int(mesh.nodes.size());
    mesh.nodes.emplace_back(coord[3 * k], coord[3 * k + 1], coord[3 * k + 2]);
  }
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> etags, enodes;
  gmsh::model::mesh::getElements(types, etags, enodes, 2, -1);
  std::map<std::size_t, int> tri_index;
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (types[t] != 2) {
      std::string name;
      int dim, order_, nn, np;
      std::vector<double> lc;
      gmsh::model::mesh::getElementProperties(types[t], name, dim, order_, nn, lc, np);
      throw MeshError(what + ": contains " + std::to_string(etags[t].size()) + " surface elements of type '" +
                      name + "'; only 3-node triangles are supported");
    }
    for (std::size_t e = 0; e < etags[t].size(); ++e) {
      std::array<int, 3> tri;
      for (int a = 0; a < 3; ++a) tri[a] = index.at(enodes[t][3 * e + a]);
      tri_index[etags[t][e]] = int(mesh.triangles.size());
      mesh.triangles.push_back(tri);
    }
  }
  if (mesh.triangles.empty()) throw MeshError(what + ": the mesh has no triangles");
  // Keep only the nodes the triangles use (geometry points such as arc centres are nodes too).
  {
    std::vector<int> used(mesh.nodes.size(), -1);
    std::vector<Eigen::Vector3d> kept;
    for (auto& tri : mesh.triangles)
      for (int& a : tri) {
        if (used[a] < 0) {
          used[a] = int(kept.size());
          kept.push_back(mesh.nodes[a]);
        }
        a = used[a];
      }
    for (auto& [tag, idx] : index) idx = used[idx];
    mesh.nodes = std::move(kept);
  }
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [dim, tag] : groups) {
    PhysicalGroup g;
    g.dim = dim;
    gmsh::model::getPhysicalName(dim, tag, g.name);
    if (g.name.empty()) g.name = std::to_string(tag);
    std::vector<std::size_t> ntags;
    std::vector<double> nc;
    gmsh::model::mesh::getNodesForPhysicalGroup(dim, tag, ntags, nc);
    for (std::size_t nt : ntags)
      if (index.at(nt) >= 0) g.nodes.push_back(index.at(nt));
    std::sort(g.nodes.begin(), g.nodes.end());
    g.nodes.erase(std::unique(g.nodes.begin(), g.nodes.end()), g.nodes.end());
    if (dim == 2) {
      std::vector<int> ents;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, ents);
      for (int ent : ents) {
        std::vector<int> ty;
        std::vector<std::vector<std::size_t>> et, en;
        gmsh::model::mesh::getElements(ty, et, en, 2, ent);
        for (const auto& list : et)
          for (std::size_t e : list) g.triangles.push_back(tri_index.at(e));
      }
      std::sort(g.triangles.begin(), g.triangles.end());
    }
    mesh.groups.push_back(std::move(g));
  }
  return mesh;
}

}  // namespace

const PhysicalGroup* TriangleMesh::group(const std::string& name) const {
  for (const PhysicalGroup& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

std::vector<std::string> TriangleMesh::group_names() const {
  std::vector<std::string> out;
  for (const PhysicalGroup& g : groups) out.push_back(g.name);
  return out;
}

TriangleMesh read_gmsh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw MeshError(path + ": no such mesh file");
  {
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    if (first.rfind("$MeshFormat", 0) != 0)
      throw MeshError(path + ": not a gmsh .msh file (no $MeshFormat header)");
    check_msh_file(in, path, std::filesystem::file_size(path));
  }
  GmshSession session;
  try {
    gmsh::open(path);
  } catch (const std::exception& e) {
    throw MeshError(path + ": gmsh could not read the file: " + e.what());
  } catch (...) {
    throw MeshError(path + ": gmsh could not read the file");
  }
  return extract(path);
}

TriangleMesh make_cylinder_mesh(const CylinderMeshSpec& s, const std::string& msh_path) {
  if (!(s.outer_diameter > s.thickness && s.thickness > 0.0 && s.height > 0.0 && s.elements >= 16)) {
    throw MeshError(
        "cylinder mesh: need outer diameter > thickness > 0, height > 0 and at least 16 elements");
  }
  const double r = 0.5 * (s.outer_diameter - s.thickness);
  const double circ = 2.0 * M_PI * r;
  // Square-ish cells: n_c around (a multiple of 4), n_z along, 2·n_c·n_z ≈ elements.
  int nc = std::max(4, int(std::lround(std::sqrt(s.elements * circ / (2.0 * s.height)) / 4.0)) * 4);
  int nz = std::max(1, int(std::lround(s.elements / (2.0 * nc))));
  GmshSession session;
  gmsh::model::add("cylinder");
  const double z0 = s.base_z;
  const int c = gmsh::model::geo::addPoint(0, 0, z0);
  int p[4];
  for (int k = 0; k < 4; ++k)
    p[k] = gmsh::model::geo::addPoint(r * std::cos(k * M_PI / 2), r * std::sin(k * M_PI / 2), z0);
  gmsh::vectorpair base;
  std::vector<int> base_curves;
  for (int k = 0; k < 4; ++k) {
    const int a = gmsh::model::geo::addCircleArc(p[k], c, p[(k + 1) % 4]);
    gmsh::model::geo::mesh::setTransfiniteCurve(a, nc / 4 + 1);
    base.emplace_back(1, a);
    base_curves.push_back(a);
  }
  // Axial layers: uniform, or three segments with the band at half the spacing.
  std::vector<double> cuts{0.0, s.height};
  if (s.waterline_band > 0.0) {
    const double lo = s.waterline_z - 0.5 * s.waterline_band - z0,
                 hi = s.waterline_z + 0.5 * s.waterline_band - z0;
    if (!(lo > 0.0 && hi < s.height))
      throw MeshError("cylinder mesh: the waterline band must lie inside the height");
    cuts = {0.0, lo, hi, s.height};
  }
  const double dz = s.height / nz;
  std::vector<int> wall, band, top_curves;
  gmsh::vectorpair current = base;
  for (std::size_t seg = 0; seg + 1 < cuts.size(); ++seg) {
    const double len = cuts[seg + 1] - cuts[seg];
    const bool is_band = cuts.size() == 4 && seg == 1;
    const int layers = std::max(1, int(std::lround(len / (is_band ? 0.5 * dz : dz))));
    gmsh::vectorpair out, next;
    gmsh::model::geo::extrude(current, 0, 0, len, out, {layers}, {}, false);
    // For each extruded curve: out = [top curve, surface, side curves…].
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].first == 2) {
        wall.push_back(out[k].second);
        if (is_band) band.push_back(out[k].second);
        next.emplace_back(out[k - 1]);
      }
    }
    current = next;
  }
  for (const auto& dt : current) top_curves.push_back(dt.second);
  gmsh::model::geo::synchronize();
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, base_curves), "base");
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, top_curves), "top");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, wall), "wall");
  if (!band.empty()) gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, band), "waterline");
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::removeDuplicateNodes();
  if (!msh_path.empty()) {
    try {
      gmsh::write(msh_path);
    } catch (...) {
      throw MeshError(msh_path + ": cannot write the mesh file");
    }
  }
  return extract("cylinder mesh");
}

}  // namespace brash::fem
