// `brash modal`: the frequency table, modes.h5 and the VTK series read back through the HDF5
// library and VTK's XML reader (the reader ParaView uses); structure-table errors name the key.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>

#include "brash_test_support.h"

using namespace brash;

namespace {
const char* kTube = R"(
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 0.5
friction = 0.15
[structure]
model = "shell"
cylinder = { diameter = 0.105, height = 1.6, base_z = 0.0, elements = 1200 }
material = "steel"
thickness = 0.005
clamp = ["base"]
damping_ratio = 0.02
modes = 6
)";
}  // namespace

TEST(ModalCommand, WritesModesAndVtkThatReadBack) {
  const auto dir = test::fresh_dir("modal_cmd");
  const auto scene = test::write_file(dir / "tube.toml", kTube);
  const test::CommandResult r = test::run_brash("modal " + scene.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frequency (Hz)"), std::string::npos);
  const auto h5 = dir / "out" / "modes.h5";
  const test::Dataset f = test::read_dataset(h5, "/frequency");
  ASSERT_EQ(f.dims, std::vector<std::uint64_t>{6});
  EXPECT_EQ(f.units, "Hz");
  // Degenerate bending pair first, near the Euler–Bernoulli value (L/D ≈ 15: within 5 %).
  const double c = std::sqrt(2.1e11 * 0.05 * 0.05 / (2 * 7850.0));
  const double f1 = 1.875104 * 1.875104 / (2 * M_PI * 1.6 * 1.6) * c;
  EXPECT_NEAR(f.values[0], f1, 0.05 * f1);
  EXPECT_NEAR(f.values[1], f.values[0], 1e-6 * f.values[0]);
  const test::Dataset z = test::read_dataset(h5, "/damping_ratio");
  EXPECT_NEAR(z.values[0], 0.02, 1e-9);  // matched at f1 (auto)
  const test::Dataset s = test::read_dataset(h5, "/shapes");
  const test::Dataset nodes = test::read_dataset(h5, "/nodes");
  const std::size_t nn = nodes.dims[0];
  ASSERT_EQ(s.dims, (std::vector<std::uint64_t>{6, nn, 6}));
  for (std::size_t a = 0; a < nn; ++a)
    if (std::abs(nodes.values[3 * a + 2]) < 1e-12) {
      for (int d = 0; d < 6; ++d) EXPECT_EQ(s.values[6 * a + d], 0.0) << "clamped base node moves";
    }
  // VTK: the first mode's file.
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "out" / "vtk" / "modes_0001.vtu").string().c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(std::size_t(g->GetNumberOfPoints()), nn);
  EXPECT_GT(g->GetNumberOfCells(), 1000);
  vtkDataArray* disp = g->GetPointData()->GetArray("displacement");
  ASSERT_NE(disp, nullptr);
  ASSERT_EQ(disp->GetNumberOfComponents(), 3);
  for (std::size_t a = 0; a < nn; a += 37)
    for (int c3 = 0; c3 < 3; ++c3)
      EXPECT_DOUBLE_EQ(disp->GetComponent(vtkIdType(a), c3), s.values[6 * a + c3]);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "vtk" / "modes.pvd"));
}

TEST(ModalCommand, StructureErrorsNameTheKey) {
  const auto dir = test::fresh_dir("modal_err");
  const auto scene = test::write_file(dir / "tube.toml", kTube);
  struct Case {
    std::string set, expect;
  } cases[] = {
      {"structure.mesh=\\\"x.msh\\\"", "`cylinder` and `mesh` exclude each other"},
      {"structure.clamp=[\\\"bottom\\\"]", "structure.clamp: the mesh has no group \"bottom\""},
      {"structure.thickness=-1", "structure.thickness"},
      {"structure.model=\\\"beam\\\"", "structure.model"},
      {"structure.modess=3", "did you mean structure.modes?"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r =
        test::run_brash("modal " + scene.string() + " --set " + c.set + " -o " + (dir / "o").string());
    EXPECT_EQ(r.exit_code, 2) << c.set << ": " << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.set << ": " << r.output;
  }
  // A missing mesh file is named.
  std::string text = kTube;
  text.replace(text.find("cylinder = {"), text.find("\nmaterial") - text.find("cylinder = {"),
               "mesh = \"nowhere.msh\"");
  const auto s2 = test::write_file(dir / "mesh.toml", text);
  const test::CommandResult r = test::run_brash("modal " + s2.string() + " -o " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nowhere.msh: no such mesh file"), std::string::npos) << r.output;
}

// Hydrodynamic added mass (docs/design/PHYSICS.md §2): a tube submerged over its whole length, bending like a
// beam, has f_wet/f_dry = √(m_s/(m_s + m_a)) with m_s = ρ·2πrt and m_a = ρ_w(C_a + 1)πr² per length
// (outside with C_a, plus the entrained water inside). Within 1 %.
TEST(ModalCommand, AddedMassLowersBendingFrequency) {
  const auto dir = test::fresh_dir("modal_added");
  std::string text = kTube;
  text += "[water]\ndensity = 1025.0\nlevel = 5.0\nadded_mass_coefficient = 1.0\n";
  const auto scene = test::write_file(dir / "tube.toml", text);
  const test::CommandResult dry =
      test::run_brash("modal " + scene.string() + " -o " + (dir / "dry").string());
  const test::CommandResult wet = test::run_brash(
      "modal " + scene.string() + " --set structure.added_mass=true -o " + (dir / "wet").string());
  ASSERT_EQ(dry.exit_code, 0) << dry.output;
  ASSERT_EQ(wet.exit_code, 0) << wet.output;
  const double fd = test::read_dataset(dir / "dry" / "modes.h5", "/frequency").values[0];
  const double fw = test::read_dataset(dir / "wet" / "modes.h5", "/frequency").values[0];
  const double r = 0.05, t = 0.005;
  const double ms = 7850.0 * 2 * M_PI * r * t, ma = 1025.0 * 2.0 * M_PI * r * r;
  EXPECT_NEAR(fw / fd, std::sqrt(ms / (ms + ma)), 0.01 * std::sqrt(ms / (ms + ma)));
}
