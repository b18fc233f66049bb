// Mesh import and generation through gmsh's API: physical groups kept, geometry as asked, and bad
// files (missing, not a mesh, non-triangle elements) rejected with the file named.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "brash/fem/mesh.h"
#include "brash_test_support.h"

using namespace brash;
using fem::MeshError;

TEST(GmshMesh, CylinderHasGroupsAndGeometry) {
  const auto dir = test::fresh_dir("gmsh_cyl");
  fem::CylinderMeshSpec s{0.55, 0.01, 2.0, -1.0, 1400, 0.2, 0.0};
  const fem::TriangleMesh m = fem::make_cylinder_mesh(s, (dir / "c.msh").string());
  ASSERT_NE(m.group("base"), nullptr);
  ASSERT_NE(m.group("top"), nullptr);
  ASSERT_NE(m.group("wall"), nullptr);
  ASSERT_NE(m.group("waterline"), nullptr);
  EXPECT_EQ(m.group("wall")->triangles.size(), m.triangles.size());
  for (const auto& p : m.nodes) {
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.27, 1e-9);
    EXPECT_GE(p.z(), -1.0 - 1e-12);
    EXPECT_LE(p.z(), 1.0 + 1e-12);
  }
  for (int n : m.group("base")->nodes) EXPECT_NEAR(m.nodes[n].z(), -1.0, 1e-12);
  for (int n : m.group("top")->nodes) EXPECT_NEAR(m.nodes[n].z(), 1.0, 1e-12);
  for (int t : m.group("waterline")->triangles)
    for (int a : m.triangles[t]) EXPECT_LE(std::abs(m.nodes[a].z()), 0.1 + 1e-12);
  // Total area: the polygonal mid-surface, within 1 % of π(D − T)H.
  double area = 0;
  for (const auto& t : m.triangles)
    area += 0.5 * (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).norm();
  EXPECT_NEAR(area, M_PI * 0.54 * 2.0, 0.01 * M_PI * 0.54 * 2.0);
  // Written and read back: the same mesh.
  const fem::TriangleMesh r = fem::read_gmsh((dir / "c.msh").string());
  EXPECT_EQ(r.nodes.size(), m.nodes.size());
  EXPECT_EQ(r.triangles.size(), m.triangles.size());
  EXPECT_EQ(r.group_names(), m.group_names());
}

TEST(GmshMesh, ShippedStructureMesh) {
  const fem::TriangleMesh m =
      fem::read_gmsh(std::string(BRASH_SOURCE_DIR) + "/meshes/cylinder_od055_t010.msh");
  EXPECT_NEAR(double(m.triangles.size()), 1400.0, 50.0);
  EXPECT_NE(m.group("base"), nullptr);
  EXPECT_NE(m.group("wall"), nullptr);
}

TEST(GmshMesh, BadFilesAreRejectedNamingTheFile) {
  const auto dir = test::fresh_dir("gmsh_bad");
  try {
    fem::read_gmsh((dir / "missing.msh").string());
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.msh: no such mesh file"), std::string::npos);
  }
  const auto junk = test::write_file(dir / "junk.msh", "hello\n");
  try {
    fem::read_gmsh(junk.string());
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.msh: not a gmsh .msh file"), std::string::npos) << e.what();
  }
  const auto broken =
      test::write_file(dir / "broken.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2\n");
  try {
    fem::read_gmsh(broken.string());
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.msh"), std::string::npos) << e.what();
  }
  // A quadrilateral surface mesh.
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("quad");
  gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(2, {1});
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::model::mesh::generate(2);
  gmsh::write((dir / "quads.msh").string());
  gmsh::finalize();
  try {
    fem::read_gmsh((dir / "quads.msh").string());
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("quads.msh: contains"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only 3-node triangles"), std::string::npos) << e.what();
  }
}

TEST(GmshMesh, MeshCommand) {
  const auto dir = test::fresh_dir("mesh_cmd");
  const auto out = dir / "pile.msh";
  test::CommandResult r = test::run_brash(
      "mesh cylinder --outer-diameter 0.55 --thickness 0.01 --height 2 --base-z -1 "
      "--elements 1400 -o " +
      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_NE(r.output.find("groups: base"), std::string::npos) << r.output;
  r = test::run_brash(
      "mesh cylinder --outer-diameter 0.55 --thickness 0.6 --height 2 --base-z -1 --elements 1400 -o " +
      out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--thickness"), std::string::npos) << r.output;
  r = test::run_brash("mesh cylinder --outer-diameter 0.55 --height 2 --base-z -1 --elements 1400 -o " +
                      out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

#ifdef _OPENMP
// gmsh::initialize sets the OpenMP thread count to gmsh's General.NumThreads (1): making or reading
// a mesh must leave the count the run asked for (before the fix every coupled run was single-threaded).
TEST(GmshMesh, LeavesTheOpenMPThreadCountAlone) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  const auto dir = test::fresh_dir("gmsh_threads");
  fem::CylinderMeshSpec s{0.55, 0.01, 2.0, -1.0, 200, 0.0, 0.0};
  fem::make_cylinder_mesh(s, (dir / "c.msh").string());
  EXPECT_EQ(omp_get_max_threads(), 3);
  fem::read_gmsh((dir / "c.msh").string());
  EXPECT_EQ(omp_get_max_threads(), 3);
  omp_set_num_threads(before);
}
#endif
