// Crushed-through cells (docs/failure-laws.md "Crushed-through cells"): a loose cell against a rigid
// cylinder, a bonded strip pushed behind it at 0.5 m/s; the skin's crushing contacts cap at
// 2e5·(2R)², the cells' at 3e5·(2R)². The front cell crushes against the skin to its limit 0.9 R,
// then the strip crushes into it; once the strip's first cell touches the skin the front cell leaves.
// No centre ever passes the skin; one cell leaves; the load stays above half the skin's cap 85 % of
// the time and never drops for a quarter of the R/v that removing the cell at the skin would leave
// empty; the crushing work lies between the two caps times the travel; the energy balance, with what
// leaves booked as outflow, closes to 1e-3 of the work put in.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"
#include "brash_test_support.h"

using namespace brash;

namespace {
const char* kScene = R"(
[run]
duration = 0.9
dt = "auto"
gravity = 0.0
impact_speed = 0.5
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.1
crushing_pressure = 3.0e5
[materials.steel]
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3
restitution = 0.3
friction = 0.1
crushing_pressure = 2.0e5      # the skin's contacts cap at 2e5·(2R)², the cells' at 3e5·(2R)²
[structure]
model = "rigid"
cylinder = { diameter = 1.0, height = 1.0, base_z = -0.5, elements = 300 }
material = "steel"
thickness = 0.02
[[ice]]                        # the cell in front, touching the skin
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [-0.601, 0.0, 0.0]
radius = 0.1
velocity = [0.5, 0.0, 0.0]
[[ice]]                        # a strip of cells behind it, bonded without limit, pushed
kind = "level"
material = "ice"
region = { x = [-2.1, -0.702], y = [-0.1, 0.1] }
thickness = 0.2
layers = 1
velocity = [0.5, 0.0, 0.0]
pusher = { velocity = [0.5, 0.0, 0.0] }
)";
}  // namespace

TEST(CrushedThrough, TheCellBehindTakesOverWithoutAGap) {
  const auto dir = test::fresh_dir("extrusion");
  const app::Scene scene = app::read_scene(test::write_file(dir / "s.toml", kScene), {});
  app::Simulation sim = app::prepare_simulation(scene, false);
  dem::DemSystem& sys = *sim.system;
  const std::size_t n0 = sys.particles().size();
  ASSERT_TRUE(sim.structure);
  const double R = 0.1, cap_skin = 2.0e5 * 4.0 * R * R, cap_ice = 3.0e5 * 4.0 * R * R;
  double first = -1.0, loaded = 0.0, after = 0.0, gap = 0.0, longest_gap = 0.0;
  while (sys.time() < scene.run.duration) {
    sim.step();
    ASSERT_LT(sim.structure->contacts->behind_skin(), 0) << "a centre passed the skin at t = " << sys.time();
    const auto load = sim.structure->contacts->take_ice_load();
    const double fx = load.force_impulse.x() / load.duration;
    if (first < 0.0 && fx > 0.99 * cap_skin) first = sys.time();
    if (first < 0.0) continue;
    after += sys.dt();
    if (fx > 0.5 * cap_skin) {
      loaded += sys.dt();
      gap = 0.0;
    } else {
      longest_gap = std::max(longest_gap, gap += sys.dt());
    }
  }
  const double travel = 0.5 * after;
  const dem::EnergyReport e = sys.energy();
  if (std::getenv("BRASH_TEST_VERBOSE"))
    std::printf(
        "extruded %lld of %zu, loaded %.4f of %.4f s, longest gap %.4f s, residual %g, external %g, "
        "dissipated %g, crushing %g, caps x travel %g .. %g\n",
        (long long)sim.extruded, n0, loaded, after, longest_gap, e.residual, e.external_work, e.dissipated,
        e.crushing, cap_skin * travel, cap_ice * travel);
  ASSERT_GT(first, 0.0) << "the front cell reached the skin's cap";
  EXPECT_EQ(sim.extruded, 1) << "the front cell, once the strip's first cell touched the skin";
  EXPECT_EQ(sys.particles().size(), n0 - 1);
  // The load stays on a cap: the skin's while a cell crushes against it, the cells' while the strip
  // crushes into the front cell. Where a rule removed the front cell at the skin, the next one would
  // stand R off it, R/v = 0.2 s without load; here the longest stretch below half the skin's cap
  // is under a quarter of that (measured: 92 % of the time loaded, the longest stretch 0.032 s, as
  // the strip's first cell closes on the skin beside the front cell before it leaves).
  EXPECT_GT(loaded / after, 0.85) << "share of the time past first contact above half the skin's cap";
  EXPECT_LT(longest_gap, 0.25 * R / 0.5);
  EXPECT_GT(e.crushing, 0.8 * cap_skin * travel);
  EXPECT_LT(e.crushing, 1.1 * cap_ice * travel);
  EXPECT_LT(std::abs(e.residual), 1e-3 * std::abs(e.external_work + e.dissipated)) << "balance";
}
