// Every error class of docs/design/INTERFACE.md yields its exit code and a message naming the key or file:
// bad input (unknown key with a suggestion, wrong type, out of range, `mesh` with `cylinder`, a
// missing or broken mesh file, a dt above the critical step) exits 2 before anything runs; an
// instability (a non-finite energy, a runaway energy balance, dt above the critical step during the
// run) exits 3 with time, step and culprit after writing the last good state to DIR/checkpoint.h5;
// keys that do not apply to the chosen model are warnings, not errors.
#include <gtest/gtest.h>

#include <cmath>

#include "brash_test_support.h"

using namespace brash;

namespace {

const char* kBase = R"(
[run]
duration = 0.05
gravity = 0.0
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
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [-0.6, 0.0, 0.0]
radius = 0.05
velocity = [1.0, 0.0, 0.0]
)";

const char* kStructure = R"(
[structure]
model = "rigid"
cylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 300 }
material = "steel"
thickness = 0.01
)";

struct Outcome {
  int code;
  std::string text;
  std::filesystem::path dir;
};

Outcome run(const std::string& name, const std::string& scene, const std::string& args = "") {
  const std::filesystem::path dir = test::fresh_dir("errors_" + name);
  const std::filesystem::path file = test::write_file(dir / "scene.toml", scene);
  const test::CommandResult r =
      test::run_brash("run " + file.string() + " " + args + " -o " + (dir / "out").string());
  return {r.exit_code, r.output, dir};
}

// dt_crit as `brash check` prints it for the scene.
double critical_step(const std::string& name, const std::string& scene) {
  const test::CommandResult c =
      test::run_brash("check " + test::write_file(test::fresh_dir(name) / "s.toml", scene).string());
  EXPECT_EQ(c.exit_code, 0) << c.output;
  const double dt_crit = test::printed_dt_crit(c.output);
  EXPECT_TRUE(std::isfinite(dt_crit)) << c.output;
  return dt_crit;
}

void expect_input_error(const Outcome& o, const std::vector<std::string>& fragments) {
  EXPECT_EQ(o.code, 2) << o.text;
  for (const std::string& f : fragments)
    EXPECT_NE(o.text.find(f), std::string::npos) << "missing '" << f << "' in:\n" << o.text;
}

}  // namespace

TEST(ErrorClasses, BadInputExitsTwoNamingTheKeyOrFile) {
  std::string s = kBase;
  expect_input_error(run("unknown", s + "[output]\nhistory_intervall = 1e-3\n"),
                     {"output.history_intervall: unknown key", "did you mean output.history_interval?"});
  expect_input_error(run("type", s + "[output]\nhistory_interval = \"often\"\n"),
                     {"output.history_interval", "expected a number"});
  expect_input_error(run("range", s + "[output]\nhistory_interval = -1.0\n"),
                     {"output.history_interval", "> 0"});
  std::string both = std::string(kBase) + kStructure;
  both.replace(both.find("material = \"steel\"\nthickness"), 0, "mesh = \"pile.msh\"\n");
  expect_input_error(run("mesh_and_cylinder", both), {"structure", "mesh", "cylinder"});
  std::string missing = std::string(kBase) + kStructure;
  missing.replace(missing.find("cylinder = {"),
                  missing.find("\nmaterial = \"steel\"\nthickness") - missing.find("cylinder = {"),
                  "mesh = \"no_such_pile.msh\"");
  const Outcome m = run("missing_mesh", missing);
  expect_input_error(m, {"no_such_pile.msh"});
  test::write_file(m.dir / "broken.msh", "$MeshFormat\nthis is not a mesh\n");
  std::string broken = missing;
  broken.replace(broken.find("no_such_pile.msh"), 16, (m.dir / "broken.msh").string());
  expect_input_error(run("broken_mesh", broken), {"broken.msh"});
  expect_input_error(run("dt_above", s, "--set run.dt=1.0"),
                     {"run.dt", "exceeds the critical time step", "--force-dt"});
}

TEST(ErrorClasses, NonFiniteEnergyExitsThreeWithACheckpoint) {
  std::string s = kBase;
  s.replace(s.find("velocity = [1.0, 0.0, 0.0]"), 26, "velocity = [1.0e300, 0.0, 0.0]");
  const Outcome o = run("nan", s, "--set run.impact_speed=1.0 --set run.dt=1e-5");
  EXPECT_EQ(o.code, 3) << o.text;
  EXPECT_NE(o.text.find("unstable at t = "), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("step "), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("not finite"), std::string::npos) << o.text;
  EXPECT_TRUE(std::filesystem::exists(o.dir / "out" / "checkpoint.h5")) << "the last good state";
}

TEST(ErrorClasses, RunawayEnergyExitsThree) {
  // Two spheres pressed together, stepped at 4 × the critical step (forced): velocity Verlet is
  // unstable, the contact pumps energy in and the balance runs away long before anything overflows.
  std::string s = kBase;
  s.replace(s.find("position = [-0.6, 0.0, 0.0]"), 27, "position = [0.0, 0.0, 0.0]");
  s.replace(s.find("velocity = [1.0, 0.0, 0.0]"), 26, "velocity = [0.0, 0.0, 0.0]");
  s += "[[ice.spheres]]\nposition = [0.099, 0.0, 0.0]\nradius = 0.05\n";
  const double dt_crit = critical_step("errors_runaway_check", s);
  const Outcome o = run("runaway", s, "--force-dt --set run.dt=" + std::to_string(4.0 * dt_crit));
  EXPECT_EQ(o.code, 3) << o.text;
  EXPECT_NE(o.text.find("energy balance has run away"), std::string::npos) << o.text;
}

TEST(ErrorClasses, DtAboveTheCriticalStepDuringTheRunExitsThree) {
  // A sphere falling 5 m onto a wall: the step chosen for its start (impact speed 0.1 m/s) is too
  // large for the 10 m/s impact; the re-estimate at a neighbour rebuild stops the run.
  std::string s = kBase;
  s.replace(s.find("gravity = 0.0"), 13, "gravity = 9.81");
  s.replace(s.find("duration = 0.05"), 15, "duration = 1.2");
  s.replace(s.find("position = [-0.6, 0.0, 0.0]"), 27, "position = [0.0, 0.0, 5.0]");
  s.replace(s.find("velocity = [1.0, 0.0, 0.0]"), 26, "velocity = [0.0, 0.0, 0.0]");
  s += "[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\nmaterial = \"steel\"\n";
  const double dt_crit = critical_step("errors_dt_during_check", s);
  const Outcome o = run("dt_during", s, "--set run.dt=" + std::to_string(0.95 * dt_crit));
  EXPECT_EQ(o.code, 3) << o.text;
  EXPECT_NE(o.text.find("exceeds the current critical step"), std::string::npos) << o.text;
  EXPECT_TRUE(std::filesystem::exists(o.dir / "out" / "checkpoint.h5"));
}

TEST(ErrorClasses, KeysOfAnotherModelAreUnusedWarnings) {
  std::string s = std::string(kBase) + kStructure + "integrator = \"hht\"\nsubsteps = 4\n";
  const Outcome o = run("unused", s);
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("unused key structure.integrator"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("unused key structure.substeps"), std::string::npos) << o.text;
}
