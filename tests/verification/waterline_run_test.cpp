// /waterline/* in a coupled run (docs/design/PHYSICS.md §4): a floating sphere held against the pile at the
// waterline by a current, on the pile's upstream generator (y = 0, so the contact is purely radial by
// symmetry, with 35 sectors so that 180° is the middle of sector 17). Every history interval, the
// sector pressures times their areas (arc × band) sum to the normal contact forces, whose resultant
// is the ice load on the structure (the mesh has a node line at 180°, so the sphere touches an edge
// and the contact is radial): equal to round-off in the normal direction (1e-6; measured 2e-8, the
// sphere's heave moves the contact off the edge line by a hair). All of it in sector 17, none
// elsewhere. The excursion (Σ|v_t|·dt at every step) matches the sliding speed of the contact point,
// v_t = tangential part of v + ω × R·x̂, integrated from the monitored sphere's sampled motion over
// the rows in contact (sampling every 5 ms of a heave of about 2 Hz: 10 %).
#include <gtest/gtest.h>

#include <cmath>

#include "brash_test_support.h"

using namespace brash;

TEST(WaterlineRun, SectorPressuresSumToTheIceLoad) {
  const std::filesystem::path dir = test::fresh_dir("waterline_run");
  const std::filesystem::path scene = test::write_file(dir / "s.toml", R"(
[run]
duration = 3.0
[output]
history_interval = 0.005
monitor_particles = [0]
[water]
current = [0.5, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 0.5
friction = 0.2
[structure]
model = "rigid"
cylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 600 }
material = "steel"
thickness = 0.01
waterline = { band = 0.2, sectors = 35 }
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [-0.45, 0.0, 0.01]
radius = 0.05
velocity = [0.5, 0.0, 0.0]
)");
  const test::CommandResult r = test::run_brash("run " + scene.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h5 = dir / "out" / "history.h5";
  const test::Dataset angle = test::read_dataset(h5, "/waterline/sector_angle");
  const test::Dataset p = test::read_dataset(h5, "/waterline/pressure");
  const test::Dataset ex = test::read_dataset(h5, "/waterline/excursion");
  const test::Dataset f = test::read_dataset(h5, "/ice_load/force");
  ASSERT_EQ(angle.values.size(), 35u);
  EXPECT_EQ(p.units, "Pa");
  EXPECT_EQ(ex.units, "m");
  const std::size_t n = f.values.size() / 3;
  ASSERT_EQ(p.values.size(), 35 * n);
  // The mesh's outer radius: mid-surface (0.55 − 0.01)/2 + t/2 = 0.275 m.
  const double area = 2.0 * M_PI * 0.275 / 35.0 * 0.2;
  int loaded = 0;
  for (std::size_t row = 0; row < n; ++row) {
    double sum = 0.0;
    for (std::size_t k = 0; k < 35; ++k) {
      sum += p.values[35 * row + k] * area;
      if (k != 17) {
        EXPECT_EQ(p.values[35 * row + k], 0.0) << "row " << row << " sector " << k;
      }
    }
    const double fx = f.values[3 * row];
    EXPECT_NEAR(sum, fx, 1e-6 * std::abs(fx) + 1e-12) << "row " << row;
    if (fx > 0.1) ++loaded;
  }
  EXPECT_GT(loaded, int(n / 2)) << "the current holds the sphere on the pile for most of the run";
  EXPECT_NEAR(angle.values[17], 180.0, 1e-12);
  const test::Dataset v = test::read_dataset(h5, "/particles/velocity");
  const test::Dataset w = test::read_dataset(h5, "/particles/angular_velocity");
  double sliding = 0.0;
  for (std::size_t row = 0; row < n; ++row) {
    if (f.values[3 * row] <= 0.0) continue;
    const double vy = v.values[3 * row + 1] + w.values[3 * row + 2] * 0.05;
    const double vz = v.values[3 * row + 2] - w.values[3 * row + 1] * 0.05;
    sliding += std::hypot(vy, vz) * 0.005;
  }
  EXPECT_GT(sliding, 0.0);
  EXPECT_NEAR(ex.values[35 * (n - 1) + 17], sliding, 0.1 * sliding);
}
