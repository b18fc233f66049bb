// Level sheets closed across periodic faces (docs/ice-bodies.md "Periodic sheets"): the generator
// bonds the last cell of each row to the first; a floating sheet drifting through the faces with the
// current stays intact and unstressed; what cannot close is refused with exit 2 naming the key.
#include <gtest/gtest.h>

#include <regex>

#include "brash_test_support.h"

namespace {

// A 2 m × 2 m sheet 0.2 m thick in two layers (R = 0.05 m: 20 × 20 cells) floating in a box periodic
// along y, drifting along y with the current at 0.5 m/s.
const char* const kSheet = R"(
[run]
duration = 0.3
[output]
history_interval = 0.01
[domain]
periodic = ["y"]
y = [-1.0, 1.0]
[water]
current = [0.0, 0.5, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[ice]]
kind = "level"
material = "ice"
region = { x = [-1.0, 1.0], y = [-1.0, 1.0] }
thickness = 0.2
layers = 2
velocity = "current"
[ice.bonds]
youngs_modulus = 1.0e8
tensile_strength = 0.5e6
cohesion = 1.0e6
friction_angle = 30.0
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

long checked_bonds(const std::string& name, const std::string& text) {
  const auto dir = brash::test::fresh_dir(name);
  const brash::test::CommandResult r =
      brash::test::run_brash("check " + brash::test::write_file(dir / "s.toml", text).string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  const std::regex line("ice\\.0: level, 1 floes, 800 spheres [^\\n]*, ([0-9]+) bonds");
  if (!std::regex_search(r.output, m, line)) {
    ADD_FAILURE() << "no bond count in: " << r.output;
    return -1;
  }
  return std::stol(m[1]);
}

}  // namespace

// 20 × 20 cells, 2 layers. Open: per layer 19·20 east + 20·19 north bonds, 400 between the layers,
// 1,920. Closed along y: each of the 20 columns of each layer gains its bond across the seam, 1,960.
TEST(PeriodicSheet, TheGeneratorClosesEachColumnAcrossTheSeam) {
  EXPECT_EQ(checked_bonds("sheet_open", replaced(kSheet, "periodic = [\"y\"]\ny = [-1.0, 1.0]\n", "")), 1920);
  EXPECT_EQ(checked_bonds("sheet_closed", kSheet), 1960);
}

// The hexagonal sheet across a y box of 12 row pairs (2.078 m = 12·2√3·R): 24 rows of 20 cells in
// each layer, all bonded across the seam. Per layer 24·19 along the rows and 24·39 between
// neighbouring rows (each of 20 cells to the two above it, less one at the row's open end), 1,392;
// with the 480 between the layers, 3,264. It drifts through the faces intact and unstressed, as the
// square sheet below.
std::string hexagonal_sheet() {
  std::string text =
      replaced(kSheet, "y = [-1.0, 1.0]\n[water]", "y = [-1.03923048454, 1.03923048454]\n[water]");
  text = replaced(text, "y = [-1.0, 1.0] }", "y = [-1.03923048454, 1.03923048454] }");
  return replaced(text, "velocity = \"current\"\n[ice.bonds]",
                  "velocity = \"current\"\npacking = \"hexagonal\"\n[ice.bonds]");
}

TEST(PeriodicSheet, AHexagonalSheetClosesAcrossTheSeamAndDriftsIntact) {
  namespace t = brash::test;
  const auto dir = t::fresh_dir("hex_sheet");
  const auto scene = t::write_file(dir / "s.toml", hexagonal_sheet());
  t::CommandResult r = t::run_brash("check " + scene.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ice.0: level, 1 floes, 960 spheres"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(", 3264 bonds"), std::string::npos) << r.output;
  r = t::run_brash("run " + scene.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h = dir / "out" / "history.h5";
  EXPECT_EQ(t::read_dataset(h, "/bonds/broken").values.back(), 0.0);
  for (double e : t::read_dataset(h, "/energy/elastic").values) EXPECT_LT(e, 1e-3);
}

// Drifting 0.15 m along y in 0.3 s, the rows nearest the faces pass through them: no bond breaks, the sheet
// keeps the current's speed (the kinetic energy ½·M·v² to 1e-3, M = 800 cells of 910·(0.1 m)³)
// and the bonds stay unstressed (elastic energy below 1e-3 J: a bond across the seam measured
// without its image would be stretched by the box length, 2 m, and break at once).
TEST(PeriodicSheet, AFloatingClosedSheetDriftsThroughTheFacesIntact) {
  const auto dir = brash::test::fresh_dir("sheet_drift");
  const auto out = dir / "out";
  const brash::test::CommandResult r = brash::test::run_brash(
      "run " + brash::test::write_file(dir / "s.toml", kSheet).string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h = out / "history.h5";
  const brash::test::Dataset broken = brash::test::read_dataset(h, "/bonds/broken");
  const brash::test::Dataset kinetic = brash::test::read_dataset(h, "/energy/kinetic");
  const brash::test::Dataset elastic = brash::test::read_dataset(h, "/energy/elastic");
  ASSERT_FALSE(broken.values.empty());
  EXPECT_EQ(broken.values.back(), 0.0);
  const double ke = 0.5 * 800.0 * 910.0 * 1e-3 * 0.25;
  for (double e : kinetic.values) EXPECT_NEAR(e, ke, 1e-3 * ke);
  for (double e : elastic.values) EXPECT_LT(e, 1e-3);
}

// What cannot close across the faces, with exit 2 naming the key.
TEST(PeriodicSheet, WhatCannotCloseIsRefused) {
  const auto dir = brash::test::fresh_dir("sheet_errors");
  auto expect_error = [&](const std::string& name, const std::string& text, const std::string& fragment) {
    const auto file = brash::test::write_file(dir / (name + ".toml"), text);
    const brash::test::CommandResult r = brash::test::run_brash("check " + file.string());
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << name << ": " << r.output;
  };
  // 2.05 m is 20.5 cells: the seam would not have the lattice's pitch.
  expect_error("width", replaced(kSheet, "y = [-1.0, 1.0]\n[water]", "y = [-1.0, 1.05]\n[water]"), "ice.0");
  expect_error("width_names", replaced(kSheet, "y = [-1.0, 1.0] }", "y = [-1.0, 1.05] }"),
               "whole number (at least 3) of cells");
  auto with = [&](const std::string& keys) {
    return replaced(kSheet, "velocity = \"current\"\n[ice.bonds]",
                    "velocity = \"current\"\n" + keys + "[ice.bonds]");
  };
  // Hexagonal: 2 m is 23.09 rows √3·R, not a whole number of row pairs 2√3·R.
  expect_error("hexagonal", with("packing = \"hexagonal\"\n"), "even row step");
  expect_error("hexagonal_names", with("packing = \"hexagonal\"\n"), "L = n·2√3·R = n·0.173205 m");
  // Turned by 45° the 2 m box is 14.14 lattice diagonals (0.1 m·√2): not a lattice vector.
  expect_error("turned", with("lattice_angle = 45.0\n"), "the box length must be a lattice vector");
  expect_error("turned_names", with("lattice_angle = 45.0\n"), "n·0.141421 m");
  expect_error("pusher_along", with("pusher = { velocity = [0.0, 0.5, 0.0] }\n"),
               "a pusher along y and domain.periodic");
  expect_error("pusher_sides", with("pusher = { velocity = [0.5, 0.0, 0.0], sides = true }\n"),
               "pusher sides = true and domain.periodic");
}

// The sheet pushed along x into a fixed wall by a far-field plate (docs/ice-bodies.md "Far-field
// walls"), the current along x (the sheet's last column, 0.85 m, reaches the wall after 0.01 s): the plate does work on it, the energy balance closes to 1 % of that
// work, and the run restarts bit for bit (the plate's speed, push and low-passed push are state;
// Z and τ come again from the scene).
TEST(PeriodicSheet, AFarFieldPlatePushesItAndRestartsBitIdentical) {
  std::string text = replaced(kSheet, "current = [0.0, 0.5, 0.0]", "current = [0.5, 0.0, 0.0]");
  text = replaced(text, "duration = 0.3", "duration = 0.06");
  text += R"(
[[wall]]
point = [-1.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
material = "ice"
velocity = "current"
far_field = { length = 4.0 }
[[wall]]
point = [0.905, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]
material = "ice"
)";
  namespace t = brash::test;
  const auto dir = t::fresh_dir("far_field_sheet");
  const auto scene = t::write_file(dir / "s.toml", text);
  const auto full = t::fresh_dir("far_field_sheet_full"), cut = t::fresh_dir("far_field_sheet_cut");
  t::CommandResult r = t::run_brash("run " + scene.string() + " -o " + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wall.0 stands for 4 m more sheet"), std::string::npos) << r.output;
  r = t::run_brash("run " + scene.string() + " -o " + cut.string() + " --interrupt-at-step 700");
  ASSERT_EQ(r.exit_code, 130) << r.output;
  r = t::run_brash("run --restart " + (cut / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  t::expect_same_history(full, cut);
  const double work = t::read_dataset(full / "history.h5", "/energy/external_work").values.back();
  const double residual = t::read_dataset(full / "history.h5", "/energy/residual").values.back();
  EXPECT_GT(work, 1.0) << "the plate pushed the sheet (J)";
  EXPECT_LT(std::abs(residual), 0.01 * work);
}
