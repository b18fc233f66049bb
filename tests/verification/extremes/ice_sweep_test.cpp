// Stability at the extremes, ice (issue 7): the dense and violent ice states users run —
// - a broken field packed to concentration 0.9 driven by a 0.5 m/s current onto the rigid pile;
// - floes pushed at 0.5 m/s against a downstream wall in a walled channel until they raft and pile
//   up on each other;
// - a bonded sheet crushing against the pile at 1 m/s (pusher).
// The channel run must actually raft (a sphere ends half a thickness above the highest start).
// Each must finish (exit 0: no NaN, no runaway energy, no particle through the structure — all
// three stop a run with exit 3), keep every history value finite, and keep the ice where it
// physically can be: inside the channel walls, outside the pile.
#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>

#include "brash_test_support.h"

using namespace brash;

namespace {

const char* kMaterials = R"(
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 0.5
friction = 0.15
)";

const char* kPile = R"(
[structure]
model = "rigid"
cylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 600 }
material = "steel"
thickness = 0.01
)";

test::CommandResult run(const std::string& name, const std::string& scene, std::filesystem::path& h5) {
  const std::filesystem::path dir = test::fresh_dir("extremes_ice_" + name);
  const std::filesystem::path file = test::write_file(dir / "s.toml", scene);
  h5 = dir / "out" / "history.h5";
  return test::run_brash("run " + file.string() + " -o " + (dir / "out").string());
}

void expect_finite(const std::filesystem::path& h5) { EXPECT_EQ(test::first_non_finite(h5), ""); }

}  // namespace

TEST(ExtremesIce, FieldPackedToNinetyPercentOntoThePile) {
  std::filesystem::path h5;
  const test::CommandResult r = run("c09", std::string(R"(
[run]
duration = 1.0
[output]
history_interval = 0.01
[water]
current = [0.5, 0.0, 0.0]
)") + kMaterials + kPile + R"(
[[ice]]
kind = "broken"
material = "ice"
region = { x = [-2.5, -0.3], y = [-1.0, 1.0] }
thickness = 0.1
layers = 1
concentration = 0.9
floe_size = [0.3, 0.8]
[ice.bonds]
tensile_strength = 0.5e6
cohesion = 1.0e6
)",
                                    h5);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_finite(h5);
  const test::Dataset f = test::read_dataset(h5, "/ice_load/force");
  double fmax = 0.0;
  for (std::size_t k = 0; k < f.values.size(); k += 3) fmax = std::max(fmax, f.values[k]);
  EXPECT_GT(fmax, 0.0) << "the packed field reaches the pile";
}

TEST(ExtremesIce, FloesRaftingAgainstAWallInAChannel) {
  std::filesystem::path h5;
  const test::CommandResult r = run("rafting", std::string(R"(
[run]
duration = 2.0
[output]
history_interval = 0.01
vtk_interval = 1.0
monitor_particles = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
[water]
current = [0.0, 0.0, 0.0]
)") + kMaterials + R"(
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]
material = "steel"
[[wall]]
point = [0.0, -0.8, 0.0]
normal = [0.0, 1.0, 0.0]
material = "steel"
[[wall]]
point = [0.0, 0.8, 0.0]
normal = [0.0, -1.0, 0.0]
material = "steel"
[[ice]]
kind = "broken"
material = "ice"
region = { x = [-3.0, -0.05], y = [-0.75, 0.75] }
thickness = 0.1
layers = 1
concentration = 0.8
floe_size = [0.3, 0.6]
velocity = [0.5, 0.0, 0.0]
pusher = { velocity = [0.5, 0.0, 0.0] }
)",
                                    h5);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_finite(h5);
  const test::Dataset x = test::read_dataset(h5, "/particles/position");
  double z_max = -1e9;
  for (std::size_t k = 0; k < x.values.size(); k += 3) {
    EXPECT_LT(x.values[k], 0.0) << "through the downstream wall";
    EXPECT_LT(std::abs(x.values[k + 1]), 0.8) << "through a channel wall";
    z_max = std::max(z_max, x.values[k + 2]);
  }
  EXPECT_TRUE(std::isfinite(z_max));
  // Rafting happened: some sphere rides at least half a thickness above where the highest started.
  auto highest = [&](const char* frame) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((h5.parent_path() / "vtk" / frame).string().c_str());
    reader->Update();
    double top = -1e9, p[3];
    for (vtkIdType k = 0; k < reader->GetOutput()->GetNumberOfPoints(); ++k) {
      reader->GetOutput()->GetPoint(k, p);
      top = std::max(top, p[2]);
      EXPECT_LT(p[0], 0.0);
      EXPECT_LT(std::abs(p[1]), 0.8);
    }
    return top;
  };
  EXPECT_GT(highest("particles_00002.vtu"), highest("particles_00000.vtu") + 0.05) << "no floe rafted";
}

TEST(ExtremesIce, SheetCrushingAtOneMetrePerSecond) {
  std::filesystem::path h5;
  const test::CommandResult r = run("crushing", std::string(R"(
[run]
duration = 0.6
[output]
history_interval = 0.005
[water]
current = [0.0, 0.0, 0.0]
)") + kMaterials + kPile + R"(
[[ice]]
kind = "level"
material = "ice"
region = { x = [-1.5, -0.29], y = [-0.8, 0.8] }
thickness = 0.2
layers = 2
velocity = [1.0, 0.0, 0.0]
pusher = { velocity = [1.0, 0.0, 0.0] }
[ice.bonds]
tensile_strength = 0.3e6
cohesion = 0.6e6
friction_angle = 30.0
compressive_strength = 2.0e6
damping_ratio = 0.2
)",
                                    h5);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_finite(h5);
  const test::Dataset broken = test::read_dataset(h5, "/bonds/broken");
  EXPECT_GT(broken.values.back(), 0.0) << "the sheet fails against the pile";
  const test::Dataset f = test::read_dataset(h5, "/ice_load/force");
  double fmax = 0.0;
  for (std::size_t k = 0; k < f.values.size(); k += 3) fmax = std::max(fmax, f.values[k]);
  EXPECT_GT(fmax, 0.0);
}
