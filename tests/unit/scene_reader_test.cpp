// Scene reading: defaults, overrides, and errors that name the key (docs/design/INTERFACE.md).
#include <gtest/gtest.h>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"
#include "brash_test_support.h"

using namespace brash;
using brash::app::InputError;

namespace {
const char* kScene = R"(
[run]
duration = 0.01
gravity = 0.0
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [0.0, 0.0, 0.0]
radius = 0.05
[[ice.spheres]]
position = [0.2, 0.0, 0.0]
radius = 0.05
velocity = [-1.0, 0.0, 0.0]
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  // A directory of the running test's own: ctest runs the tests of this file in parallel processes,
  // and a shared one was emptied under another test's feet.
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = test::fresh_dir(std::string("scene_reader_") + (info ? info->name() : "any"));
  const auto file = test::write_file(dir / "scene.toml", text);
  try {
    app::read_scene(file, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}
}  // namespace

TEST(SceneReader, DefaultsAreResolved) {
  const auto dir = test::fresh_dir("scene_reader_ok");
  const app::Scene s = app::read_scene(test::write_file(dir / "scene.toml", kScene), {});
  EXPECT_EQ(s.n_listed_particles(), 2u);
  EXPECT_FALSE(s.run.dt.has_value());
  EXPECT_DOUBLE_EQ(s.run.dt_safety, 0.2);
  EXPECT_DOUBLE_EQ(s.output.history_interval, 1e-3);
  EXPECT_EQ(s.output.dir, dir / "runs/scene");
  EXPECT_NE(s.resolved_toml.find("dt_safety = 0.2"), std::string::npos);
  EXPECT_NE(s.resolved_toml.find("law = 'hertz'"), std::string::npos);
}

TEST(SceneReader, OverridesWithAndWithoutIndex) {
  const auto dir = test::fresh_dir("scene_reader_set");
  const auto file = test::write_file(dir / "scene.toml", kScene);
  const app::Scene s = app::read_scene(
      file, {"run.dt=1e-5", "ice.0.spheres.1.radius=0.04", "ice.spheres.0.velocity=[0.5, 0, 0]",
             "materials.ice.friction=0.5", "contact.law=linear"});
  EXPECT_DOUBLE_EQ(*s.run.dt, 1e-5);
  EXPECT_DOUBLE_EQ(s.ice[0].spheres[1].radius, 0.04);
  EXPECT_DOUBLE_EQ(s.ice[0].spheres[0].velocity.x(), 0.5);
  EXPECT_DOUBLE_EQ(s.materials[0].friction, 0.5);
  EXPECT_EQ(s.contact.law, dem::LawKind::linear);
  EXPECT_NE(error_of(kScene, {"run.dt"}).find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"ice.0.spheres.7.radius=1"}).find("no index 7"), std::string::npos);
}

TEST(SceneReader, ErrorsNameTheKey) {
  std::string s = kScene;
  std::string e = error_of(replaced(s, "radius = 0.05\n[[ice.spheres]]", "radius = -0.05\n[[ice.spheres]]"));
  EXPECT_NE(e.find("ice.0.spheres.0.radius"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = error_of(replaced(s, "poisson_ratio = 0.33", "poisson_ratio = 0.5"));
  EXPECT_NE(e.find("materials.ice.poisson_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("scene.toml:8"), std::string::npos) << e;
  e = error_of(replaced(s, "restitution = 0.3", "restitution = 0.0"));
  EXPECT_NE(e.find("materials.ice.restitution"), std::string::npos) << e;
  e = error_of(replaced(s, "restitution = 0.3", "restitution = 1.5"));
  EXPECT_NE(e.find("materials.ice.restitution"), std::string::npos) << e;
  e = error_of(replaced(s, "gravity = 0.0", "gravty = 0.0"));
  EXPECT_NE(e.find("run.gravty: unknown key (did you mean run.gravity?)"), std::string::npos) << e;
  e = error_of(replaced(s, "duration = 0.01", "duration = \"long\""));
  EXPECT_NE(e.find("run.duration: expected a number, got a string"), std::string::npos) << e;
  e = error_of(replaced(s, "material = \"ice\"", "material = \"ise\""));
  EXPECT_NE(e.find("did you mean \"ice\""), std::string::npos) << e;
  e = error_of(s + "\n[output]\nmonitor_particles = [5]\n");
  EXPECT_NE(e.find("output.monitor_particles: no particle with id 5"), std::string::npos) << e;
  e = error_of("[run\nduration = 1");
  EXPECT_NE(e.find("scene.toml:1"), std::string::npos) << e;
}

// pusher = { velocity = "current" } (the study scenes: one key changes the ice's and the pusher's
// speed) and the strain-rate keys of [ice.bonds] (docs/physics-choices.md §31).
TEST(SceneReader, PusherFollowsTheCurrentAndRateKeys) {
  const std::string level = R"(
[run]
duration = 0.01
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[water]
density = 1025.0
current = [0.07, 0.0, 0.0]
[[ice]]
kind = "level"
material = "ice"
region = { x = [-1.0, 0.0], y = [-0.5, 0.5] }
thickness = 0.2
pusher = { velocity = "current" }
[ice.bonds]
cohesion = 1.0e6
strain_rate_transition = 0.06
)";
  const auto dir = test::fresh_dir("scene_reader_pusher");
  const app::Scene sc =
      app::read_scene(test::write_file(dir / "scene.toml", level), {"water.current=[0.03, 0.0, 0.0]"});
  ASSERT_TRUE(sc.ice[0].pusher.has_value());
  EXPECT_EQ(sc.ice[0].pusher->x(), 0.03) << "the pusher takes the overridden current";
  EXPECT_EQ(sc.ice[0].bonds.rate_transition, 0.06);
  EXPECT_EQ(sc.ice[0].bonds.rate_exponent, 0.22);
  EXPECT_EQ(sc.ice[0].bonds.brittle_ratio, 0.5);
  std::string e = error_of(level.substr(0, level.find("[water]")) + level.substr(level.find("[[ice]]")));
  EXPECT_NE(e.find("pusher velocity = \"current\" needs a [water] table"), std::string::npos) << e;
  std::string t = level;
  t.replace(t.find("\"current\" }"), 11, "\"wind\" }");
  e = error_of(t);
  EXPECT_NE(e.find("ice.0.pusher.velocity"), std::string::npos) << e;
  t = level;
  t.replace(t.find("cohesion = 1.0e6\n"), 17, "");
  e = error_of(t);
  EXPECT_NE(e.find("strain_rate_transition"), std::string::npos) << e;
  EXPECT_NE(e.find("both are unlimited"), std::string::npos) << e;
  t = level + "brittle_ratio = 1.5\n";
  e = error_of(t);
  EXPECT_NE(e.find("ice.0.bonds.brittle_ratio"), std::string::npos) << e;
}

// A level sheet with its lattice turned 45° (the tests of lattice_angle and packing).
const char* const kTurnedSheet = R"(
[run]
duration = 0.01
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[water]
density = 1025.0
current = [0.07, 0.0, 0.0]
[[ice]]
kind = "level"
material = "ice"
region = { x = [-1.0, 0.0], y = [-0.5, 0.5] }
thickness = 0.2
lattice_angle = 45.0
[ice.bonds]
cohesion = 1.0e6
)";

// lattice_angle (docs/ice-bodies.md "Turned lattice"): read for a level sheet, refused outside
// [−45°, 45°] and with what assumes the lattice's rows along x (the fitted front, the pusher's
// column, the recycler), each naming the key.
TEST(SceneReader, LatticeAngle) {
  const std::string level = kTurnedSheet;
  const auto dir = test::fresh_dir("scene_reader_lattice_angle");
  EXPECT_EQ(app::read_scene(test::write_file(dir / "scene.toml", level), {}).ice[0].lattice_angle, 45.0);
  std::string e = error_of(level, {"ice.0.lattice_angle=60.0"});
  EXPECT_NE(e.find("ice.0.lattice_angle"), std::string::npos) << e;
  e = error_of(level, {"ice.0.front=\"fit\""});
  EXPECT_NE(e.find("ice.0.lattice_angle"), std::string::npos) << e;
  EXPECT_NE(e.find("front = \"fit\""), std::string::npos) << e;
  e = error_of(level, {"ice.0.pusher={ velocity = \"current\" }"});
  EXPECT_NE(e.find("[ice.pusher]"), std::string::npos) << e;
  e = error_of(level, {"ice.0.recycle=true"});
  EXPECT_NE(e.find("recycle"), std::string::npos) << e;
}

// packing (docs/ice-bodies.md "Hexagonal packing"): read for a level sheet, with lattice_angle too;
// refused with another value, with front = "fit", with recycle and with a calibration specimen, each
// naming the key.
TEST(SceneReader, Packing) {
  const std::string level = kTurnedSheet;  // with packing = "hexagonal", lattice_angle = 20 below
  const auto dir = test::fresh_dir("scene_reader_packing");
  const std::vector<std::string> hex = {"ice.0.packing=\"hexagonal\"", "ice.0.lattice_angle=20.0"};
  const app::Scene sc = app::read_scene(test::write_file(dir / "scene.toml", level), hex);
  EXPECT_TRUE(sc.ice[0].hexagonal);
  EXPECT_EQ(sc.ice[0].lattice_angle, 20.0);
  EXPECT_FALSE(app::read_scene(dir / "scene.toml", {}).ice[0].hexagonal);
  std::string e = error_of(level, {"ice.0.packing=\"random\""});
  EXPECT_NE(e.find("ice.0.packing"), std::string::npos) << e;
  e = error_of(level, {"ice.0.packing=\"hexagonal\"", "ice.0.front=\"fit\"", "ice.0.lattice_angle=0.0"});
  EXPECT_NE(e.find("ice.0.packing"), std::string::npos) << e;
  EXPECT_NE(e.find("front = \"fit\""), std::string::npos) << e;
  e = error_of(level, {"ice.0.packing=\"hexagonal\"", "ice.0.recycle=true", "ice.0.lattice_angle=0.0"});
  EXPECT_NE(e.find("ice.0.packing"), std::string::npos) << e;
  EXPECT_NE(e.find("recycle"), std::string::npos) << e;
  const std::filesystem::path bending = test::scenes_dir() / "calibration_bending.toml";
  try {
    app::read_scene(bending, {"ice.0.packing=\"hexagonal\""});
    ADD_FAILURE() << "a hexagonal calibration specimen was accepted";
  } catch (const app::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("ice.0.packing"), std::string::npos) << err.what();
  }
}

// The failure-law keys (docs/failure-laws.md): read where given, and each refused with its key and
// the reason where it has nothing to act on or is out of range.
TEST(SceneReader, FailureLawKeys) {
  const std::string level = R"(
[run]
duration = 0.01
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
crushing_pressure = 1.5e6
[[ice]]
kind = "level"
material = "ice"
region = { x = [-1.0, 0.0], y = [-0.5, 0.5] }
thickness = 0.2
[ice.bonds]
tensile_strength = 0.6e6
compressive_strength = 2.5e6
plastic_shortening = 0.05
fracture_energy = 50.0
)";
  const auto dir = test::fresh_dir("scene_reader_failure");
  const app::Scene sc = app::read_scene(test::write_file(dir / "scene.toml", level), {});
  EXPECT_EQ(sc.materials[0].crushing_pressure, 1.5e6);
  EXPECT_TRUE(sc.materials[0].crushing_face) << "the face area is the default";
  EXPECT_EQ(sc.ice[0].bonds.plastic_shortening, 0.05);
  EXPECT_EQ(sc.ice[0].bonds.fracture_energy, 50.0);
  std::string e = error_of(replaced(level, "compressive_strength = 2.5e6\n", ""));
  EXPECT_NE(e.find("ice.0.bonds.plastic_shortening"), std::string::npos) << e;
  EXPECT_NE(e.find("compressive_strength, which is unlimited"), std::string::npos) << e;
  e = error_of(replaced(level, "tensile_strength = 0.6e6\n", ""));
  EXPECT_NE(e.find("ice.0.bonds.fracture_energy"), std::string::npos) << e;
  e = error_of(replaced(level, "plastic_shortening = 0.05", "plastic_shortening = 1.5"));
  EXPECT_NE(e.find("ice.0.bonds.plastic_shortening"), std::string::npos) << e;
  e = error_of(replaced(level, "crushing_pressure = 1.5e6", "crushing_pressure = -1.0"));
  EXPECT_NE(e.find("materials.ice.crushing_pressure"), std::string::npos) << e;
  e = error_of(
      replaced(level, "crushing_pressure = 1.5e6", "crushing_pressure = 1.5e6\ncrushing_area = \"edge\""));
  EXPECT_NE(e.find("materials.ice.crushing_area"), std::string::npos) << e;
  const app::Scene contact =
      app::read_scene(test::write_file(dir / "contact.toml",
                                       replaced(level, "crushing_pressure = 1.5e6",
                                                "crushing_pressure = 1.5e6\ncrushing_area = \"contact\"")),
                      {});
  EXPECT_FALSE(contact.materials[0].crushing_face);
  // The rate law: a ductile pressure above the brittle one, with its transition speed.
  const std::string rate = "crushing_pressure = 1.5e6\nductile_pressure = 3.0e6\ntransition_speed = 0.02";
  const app::Scene rated = app::read_scene(
      test::write_file(dir / "rate.toml", replaced(level, "crushing_pressure = 1.5e6", rate)), {});
  EXPECT_EQ(rated.materials[0].ductile_pressure, 3.0e6);
  EXPECT_EQ(rated.materials[0].transition_speed, 0.02);
  EXPECT_EQ(rated.materials[0].creep_exponent, 3.0) << "Glen's n is the default";
  e = error_of(
      replaced(level, "crushing_pressure = 1.5e6", "crushing_pressure = 1.5e6\nductile_pressure = 1.0e6"));
  EXPECT_NE(e.find("materials.ice.ductile_pressure"), std::string::npos) << e;
  EXPECT_NE(e.find("above crushing_pressure"), std::string::npos) << e;
  e = error_of(
      replaced(level, "crushing_pressure = 1.5e6", "crushing_pressure = 1.5e6\nductile_pressure = 3.0e6"));
  EXPECT_NE(e.find("materials.ice.transition_speed"), std::string::npos) << e;
  e = error_of(replaced(level, "crushing_pressure = 1.5e6", rate + "\ncreep_exponent = 0.5"));
  EXPECT_NE(e.find("materials.ice.creep_exponent"), std::string::npos) << e;
  const app::Scene stray = app::read_scene(
      test::write_file(dir / "stray.toml",
                       replaced(level, "crushing_pressure = 1.5e6", "transition_speed = 0.02")),
      {});
  EXPECT_NE(std::find(stray.unused_keys.begin(), stray.unused_keys.end(), "materials.ice.transition_speed"),
            stray.unused_keys.end())
      << "without a ductile pressure the key does not apply";
}

// [[wall]] velocity: absent is a wall at rest; "current" is the (overridden) current; another string
// or "current" without [water] is an error naming the key.
TEST(SceneReader, WallVelocityFollowsTheCurrent) {
  const std::string base = R"(
[run]
duration = 0.01
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[water]
current = [0.07, 0.0, 0.0]
[[ice]]
kind = "spheres"
material = "ice"
spheres = [{ position = [0.0, 0.0, 0.0], radius = 0.05 }]
[[wall]]
point = [-1.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
material = "ice"
)";
  const auto dir = test::fresh_dir("scene_reader_wall_velocity");
  app::Scene sc = app::read_scene(test::write_file(dir / "rest.toml", base), {});
  EXPECT_EQ(sc.walls[0].velocity, dem::Vec3::Zero());
  sc = app::read_scene(test::write_file(dir / "current.toml", base + "velocity = \"current\"\n"),
                       {"water.current=[0.03, 0.01, 0.0]"});
  EXPECT_EQ(sc.walls[0].velocity, dem::Vec3(0.03, 0.01, 0.0)) << "the wall takes the overridden current";
  std::string e = error_of(base + "velocity = \"wind\"\n");
  EXPECT_NE(e.find("wall.0.velocity"), std::string::npos) << e;
  std::string dry = base;
  dry.replace(dry.find("[water]\ncurrent = [0.07, 0.0, 0.0]\n"), 34, "");
  e = error_of(dry + "velocity = \"current\"\n");
  EXPECT_NE(e.find("wall.0.velocity = \"current\" needs a [water] table"), std::string::npos) << e;
  // A driven wall: drive_force with a mass and a velocity (its top speed); each missing one named.
  sc = app::read_scene(
      test::write_file(dir / "driven.toml", base + "velocity = \"current\"\ndrive_force = 1e5\nmass = 2e4\n"),
      {});
  EXPECT_EQ(sc.walls[0].drive_force, 1e5);
  EXPECT_EQ(sc.walls[0].mass, 2e4);
  e = error_of(base + "drive_force = 1e5\nmass = 2e4\n");
  EXPECT_NE(e.find("wall.0.drive_force"), std::string::npos) << e;
  EXPECT_NE(e.find("a velocity as well"), std::string::npos) << e;
  e = error_of(base + "velocity = \"current\"\ndrive_force = 1e5\n");
  EXPECT_NE(e.find("a mass as well"), std::string::npos) << e;
  e = error_of(base + "velocity = \"current\"\nmass = 2e4\n");
  EXPECT_NE(e.find("wall.0.mass"), std::string::npos) << e;
  e = error_of(base + "velocity = \"current\"\ndrive_force = -1.0\nmass = 2e4\n");
  EXPECT_NE(e.find("wall.0.drive_force"), std::string::npos) << e;
  // A far-field wall: { length > 0 } with a velocity, without drive_force; each fault named.
  sc = app::read_scene(
      test::write_file(dir / "far.toml", base + "velocity = \"current\"\nfar_field = { length = 30.0 }\n"),
      {});
  EXPECT_EQ(sc.walls[0].far_length, 30.0);
  e = error_of(base + "far_field = { length = 30.0 }\n");
  EXPECT_NE(e.find("wall.0.far_field"), std::string::npos) << e;
  EXPECT_NE(e.find("a velocity as well"), std::string::npos) << e;
  e = error_of(base + "velocity = \"current\"\nfar_field = 30.0\n");
  EXPECT_NE(e.find("wall.0.far_field: expected a table { length = L }"), std::string::npos) << e;
  e = error_of(base + "velocity = \"current\"\nfar_field = { length = -1.0 }\n");
  EXPECT_NE(e.find("wall.0.far_field.length"), std::string::npos) << e;
  e = error_of(base + "velocity = \"current\"\nfar_field = {}\n");
  EXPECT_NE(e.find("wall.0.far_field.length"), std::string::npos) << e;
  e = error_of(base +
               "velocity = \"current\"\ndrive_force = 1e5\nmass = 2e4\nfar_field = { length = 30.0 }\n");
  EXPECT_NE(e.find("no drive_force with it"), std::string::npos) << e;
}
