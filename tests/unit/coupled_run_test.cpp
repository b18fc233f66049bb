// `brash run` with a [structure]: the coupled datasets in history.h5 (units, lengths), the momentum
// the ice gave the structure against the ice load record, the coupling limit in `check`, and a
// particle behind the skin stopping the run with exit 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "brash_test_support.h"

using namespace brash;

namespace {
const char* kScene = R"(
[run]
duration = 0.25
dt = 2e-5
gravity = 0.0
[output]
history_interval = 1e-4
monitor_particles = [0]
[materials.ice]
density = 910.0
youngs_modulus = 1e8
poisson_ratio = 0.33
restitution = 0.5
friction = 0.2
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 0.5
friction = 0.2
[structure]
model = "MODEL"
cylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 600 }
material = "steel"
thickness = 0.01
clamp = ["base"]
damping_ratio = 0.05
substeps = 5
monitor = { top = [0.27, 0.0, 1.0] }
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [XPOS, 0.0, 0.0]
radius = 0.05
velocity = [1.0, 0.0, 0.0]
)";

std::string scene(const std::string& model, double x) {
  std::string s = kScene;
  s.replace(s.find("MODEL"), 5, model);
  s.replace(s.find("XPOS"), 4, std::to_string(x));
  return s;
}
}  // namespace

TEST(CoupledRun, HistoryHasTheCoupledDatasets) {
  for (const std::string model : {"rigid", "modal", "shell"}) {
    const auto dir = test::fresh_dir("coupled_" + model);
    const auto file = test::write_file(dir / "s.toml", scene(model, -0.34));
    const test::CommandResult r = test::run_brash("run " + file.string() + " -o " + (dir / "out").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto h5 = dir / "out" / "history.h5";
    const std::size_t n = test::read_dataset(h5, "/time").values.size();
    for (const char* name : {"/ice_load/force", "/ice_load/moment", "/ice_load/force_max"}) {
      const test::Dataset d = test::read_dataset(h5, name);
      EXPECT_EQ(d.dims, (std::vector<std::uint64_t>{n, 3})) << name;
      EXPECT_FALSE(d.units.empty());
    }
    EXPECT_EQ(test::read_dataset(h5, "/energy/structure").dims, std::vector<std::uint64_t>{n});
    // Every dataset has units; every series has a row per sample; the fixed ones their own length.
    const std::vector<std::string> fixed = {"particles/id", "structure/monitor_names",
                                            "waterline/sector_angle", "structure/modes/frequency",
                                            "bonds/events"};
    for (std::string name : test::dataset_names(h5)) {
      if (!test::is_float_dataset(h5, name)) continue;
      const test::Dataset d = test::read_dataset(h5, name);
      if (name.front() == '/') name.erase(0, 1);
      EXPECT_FALSE(d.units.empty()) << name;
      if (std::find(fixed.begin(), fixed.end(), name) == fixed.end()) {
        EXPECT_EQ(d.dims.at(0), n) << name;
      }
    }
    for (const char* name : {"/waterline/pressure", "/waterline/excursion", "/waterline/abrasion"})
      EXPECT_EQ(test::read_dataset(h5, name).dims, (std::vector<std::uint64_t>{n, 36})) << name;
    EXPECT_EQ(test::has_dataset(h5, "/structure/modes/frequency"), model != "rigid");
    if (model == "rigid") {
      // A closed, damped scene (one sphere bouncing off a rigid pile, no gravity or water): the energy
      // balance closes to 1 % of the sphere's kinetic energy at every sample.
      const test::Dataset res = test::read_dataset(h5, "/energy/residual");
      const double ke0 = 0.5 * 910.0 * 4.0 / 3.0 * M_PI * 0.05 * 0.05 * 0.05 * 1.0;
      for (double e : res.values) EXPECT_LT(std::abs(e), 0.01 * ke0);
    }
    EXPECT_EQ(test::read_dataset(h5, "/structure/displacement").dims, (std::vector<std::uint64_t>{n, 1, 3}));
    // Momentum: the sphere's momentum change equals the impulse of the recorded ice load
    // (Σ interval-average force × interval) within 1e-6.
    const test::Dataset f = test::read_dataset(h5, "/ice_load/force");
    const test::Dataset t = test::read_dataset(h5, "/time");
    const test::Dataset v = test::read_dataset(h5, "/particles/velocity");
    double impulse = 0;
    for (std::size_t k = 0; k < n; ++k)
      impulse += f.values[3 * k] * (t.values[k] - (k ? t.values[k - 1] : 0.0));
    const double m = 910.0 * 4.0 / 3.0 * M_PI * 0.05 * 0.05 * 0.05;
    const double dp = m * (v.values[3 * (n - 1)] - 1.0);
    EXPECT_GT(impulse, 0.0) << model << ": no load recorded";
    EXPECT_NEAR(impulse, -dp, 1e-6 * std::abs(dp)) << model;
    // Base reaction: over the run the supports take back the ice's impulse, less the structure's
    // final momentum (its vibration is damped out by the end, ζ = 5 %): ∫(R_x + F_x) dt within 2 %
    // of ∫F_x dt, the reaction sampled at every structure step.
    const test::Dataset br = test::read_dataset(h5, "/structure/base_reaction");
    ASSERT_EQ(br.dims, (std::vector<std::uint64_t>{n, 6}));
    double reaction = 0;
    for (std::size_t k = 0; k < n; ++k)
      reaction += br.values[6 * k] * (t.values[k] - (k ? t.values[k - 1] : 0.0));
    EXPECT_NEAR(reaction + impulse, 0.0, 0.02 * impulse) << model << ": reaction impulse " << reaction;
  }
}

TEST(CoupledRun, CheckPrintsTheCouplingLimit) {
  const auto dir = test::fresh_dir("coupled_check");
  const auto file = test::write_file(dir / "s.toml", scene("shell", -0.34));
  const test::CommandResult r = test::run_brash("check " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("coupling limit"), std::string::npos);
  EXPECT_NE(r.output.find("DEM steps per structure step"), std::string::npos);
}

TEST(CoupledRun, ParticleBehindTheSkinStopsTheRun) {
  const auto dir = test::fresh_dir("coupled_behind");
  // Inside the hollow pile, moving towards its wall: it meets the one-sided outer skin from behind.
  const auto file = test::write_file(dir / "s.toml", scene("rigid", 0.15));
  const test::CommandResult r = test::run_brash("run " + file.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("behind the structure's skin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle 0"), std::string::npos) << r.output;
}

// A coupled run gives the same bits with 1 and 2 threads (docs/design/ARCHITECTURE.md "Threads").
TEST(CoupledRun, OneAndTwoThreadsGiveIdenticalHistories) {
  const auto dir = test::fresh_dir("coupled_threads");
  const auto file = test::write_file(dir / "s.toml", scene("shell", -0.34));
  for (int threads : {1, 2}) {
    const test::CommandResult r =
        test::run_brash("run " + file.string() + " --set run.duration=0.08 -o " +
                        (dir / std::string("t").append(std::to_string(threads))).string() + " --threads " +
                        std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const std::string& name : test::dataset_names(dir / "t1" / "history.h5")) {
    if (!test::is_float_dataset(dir / "t1" / "history.h5", name)) continue;  // names, not series
    const test::Dataset a = test::read_dataset(dir / "t1" / "history.h5", name);
    const test::Dataset b = test::read_dataset(dir / "t2" / "history.h5", name);
    ASSERT_EQ(a.values.size(), b.values.size()) << name;
    for (std::size_t k = 0; k < a.values.size(); ++k)
      ASSERT_EQ(std::memcmp(&a.values[k], &b.values[k], sizeof(double)), 0) << name << "[" << k << "]";
  }
}

// VTK frames of a run read back with VTK's XML reader (the one ParaView uses): counts and arrays, and
// the particle positions equal to history.h5 at the same time, bit for bit.
TEST(CoupledRun, VtkFramesReadBack) {
  const auto dir = test::fresh_dir("coupled_vtk");
  const auto file = test::write_file(dir / "s.toml", scene("shell", -0.34));
  const test::CommandResult r =
      test::run_brash("run " + file.string() + " --set run.duration=0.06 --set output.vtk_interval=0.02 -o " +
                      (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto vtk = dir / "out" / "vtk";
  for (const char* f :
       {"particles.pvd", "structure.pvd", "contacts.pvd", "particles_00003.vtu", "structure_00003.vtu"})
    ASSERT_TRUE(std::filesystem::exists(vtk / f)) << f;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((vtk / "particles_00002.vtu").string().c_str());  // t = 0.04 s
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 1);
  for (const char* name : {"id", "radius", "velocity", "angular_velocity", "force", "material", "floe_id"})
    EXPECT_NE(g->GetPointData()->GetArray(name), nullptr) << name;
  const auto h5 = dir / "out" / "history.h5";
  const test::Dataset t = test::read_dataset(h5, "/time");
  const test::Dataset x = test::read_dataset(h5, "/particles/position");
  std::size_t row = 0;
  while (row < t.values.size() && std::abs(t.values[row] - 0.04) > 1e-9) ++row;
  ASSERT_LT(row, t.values.size());
  double p[3];
  g->GetPoint(0, p);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], x.values[3 * row + std::size_t(c)]);
  vtkNew<vtkXMLUnstructuredGridReader> sr;
  sr->SetFileName((vtk / "structure_00002.vtu").string().c_str());
  sr->Update();
  vtkUnstructuredGrid* s = sr->GetOutput();
  EXPECT_GT(s->GetNumberOfCells(), 500);
  ASSERT_NE(s->GetPointData()->GetArray("displacement"), nullptr);
  EXPECT_EQ(s->GetPointData()->GetArray("displacement")->GetNumberOfComponents(), 3);
  for (const char* name : {"contact_pressure", "membrane_forces", "bending_moments"})
    EXPECT_NE(s->GetCellData()->GetArray(name), nullptr) << name;
}

// The particles' bonded_faces count each intact bond once at each end: over a bonded sheet's first
// frame Σ bonded_faces = 2 × the bonds with broken = 0 in the bonds frame (an identity, exact), an
// interior cell of the two-layer sheet has its 4 in-plane and 1 vertical faces bonded, and no cell
// has more than its 6 faces.
TEST(CoupledRun, BondedFacesCountEachIntactBondAtBothEnds) {
  const auto dir = test::fresh_dir("coupled_vtk_bonds");
  const test::CommandResult r = test::run_brash(
      "run " + (test::scenes_dir() / "level_ice_pile.toml").string() +
      " --set run.duration=0.002 --set output.vtk_interval=0.001 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  vtkNew<vtkXMLUnstructuredGridReader> pr, br;
  pr->SetFileName((dir / "out" / "vtk" / "particles_00000.vtu").string().c_str());
  pr->Update();
  br->SetFileName((dir / "out" / "vtk" / "bonds_00000.vtu").string().c_str());
  br->Update();
  vtkDataArray* faces = pr->GetOutput()->GetPointData()->GetArray("bonded_faces");
  vtkDataArray* broken = br->GetOutput()->GetCellData()->GetArray("broken");
  ASSERT_NE(faces, nullptr);
  ASSERT_NE(broken, nullptr);
  double sum = 0.0, most = 0.0;
  int five = 0;
  for (vtkIdType i = 0; i < faces->GetNumberOfTuples(); ++i) {
    const double f = faces->GetTuple1(i);
    sum += f;
    most = std::max(most, f);
    five += f == 5.0;
  }
  double intact = 0.0;
  for (vtkIdType k = 0; k < broken->GetNumberOfTuples(); ++k) intact += broken->GetTuple1(k) == 0.0;
  ASSERT_GT(intact, 100.0);
  EXPECT_EQ(sum, 2.0 * intact);
  EXPECT_LE(most, 6.0);
  EXPECT_GT(five, 0);
}
