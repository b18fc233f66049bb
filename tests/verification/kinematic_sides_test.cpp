// Kinematic sides of a level sheet (`[ice.pusher] sides = true`; docs/design/INTERFACE.md): the pusher
// holds the first column upstream and, with sides, the first and last rows across the push, each cell
// at the pusher's velocity with all six degrees of freedom prescribed; every other cell is free.
// After a run in a current, the held cells have moved by exactly v·t and kept their height.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"
#include "brash_test_support.h"

using namespace brash;

namespace {
std::string scene_text(bool sides) {
  return std::string(R"(
[run]
duration = 0.2
dt = "auto"
gravity = 9.81
[water]
density = 1025.0
current = [0.1, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.1
[[ice]]
kind = "level"
material = "ice"
region = { x = [-1.0, 0.0], y = [-0.6, 0.6] }
thickness = 0.2
layers = 2
velocity = "current"
pusher = { velocity = "current", sides = )") +
         (sides ? "true" : "false") + R"( }
[ice.bonds]
tensile_strength = 0.5e6
)";
}
}  // namespace

TEST(KinematicSides, ThePusherHoldsTheUpstreamColumnAndBothSideRows) {
  const double R = 0.05;
  for (bool sides : {false, true}) {
    const auto dir = test::fresh_dir(std::string("kinematic_sides_") + (sides ? "on" : "off"));
    app::Simulation sim = app::prepare_simulation(
        app::read_scene(test::write_file(dir / "s.toml", scene_text(sides)), {}), false);
    const auto& P = sim.system->particles();
    double y_low = 1e9, y_high = -1e9, x_low = 1e9;
    for (std::size_t i = 0; i < P.size(); ++i) {
      y_low = std::min(y_low, P.x[i].y());
      y_high = std::max(y_high, P.x[i].y());
      x_low = std::min(x_low, P.x[i].x());
    }
    std::vector<dem::Vec3> start(P.x.begin(), P.x.end());
    std::size_t held = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const bool upstream = P.x[i].x() - x_low < R;
      const bool side = P.x[i].y() - y_low < R || y_high - P.x[i].y() < R;
      const bool expect_held = upstream || (sides && side);
      EXPECT_EQ(P.inv_mass[i] == 0.0, expect_held) << "sides " << sides << " at " << P.x[i].transpose();
      held += expect_held;
    }
    // 10 columns × 12 rows × 2 layers; held: the upstream column (12 × 2) and, with sides, the two side
    // rows' other 9 cells each (2 × 9 × 2).
    EXPECT_EQ(P.size(), 240u);
    EXPECT_EQ(held, sides ? 24u + 36u : 24u);
    const std::int64_t steps = 2000;
    for (std::int64_t k = 0; k < steps; ++k) sim.step();
    const double t = double(steps) * sim.dt;
    const auto& Q = sim.system->particles();
    for (std::size_t i = 0; i < Q.size(); ++i) {
      if (Q.inv_mass[i] != 0.0) continue;
      EXPECT_NEAR(Q.x[i].x() - start[i].x(), 0.1 * t, 1e-9) << i;
      EXPECT_NEAR(Q.x[i].z(), start[i].z(), 1e-12) << i;
    }
  }
}
