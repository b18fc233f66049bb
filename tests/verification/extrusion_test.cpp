// Crushed-through cells (docs/failure-laws.md "Crushed-through cells"): a bonded strip of ice cells
// pushed at 0.5 m/s into a rigid cylinder through crushing contacts (p_c·(2R)² cap). A cell whose
// plastic overlap with the skin reaches its radius leaves the run, so no centre ever passes the skin
// however far the strip travels; the count of cells falls by the count extruded; the energy balance,
// with what leaves booked as outflow, closes to 1e-3 of the work put in; each extruded cell took the
// cap's plastic work over a plastic overlap of R, p_c·(2R)²·R, so the crushing work booked lies
// between n and n + 1 times that (the next cell has begun; measured: 3200.69 J for n = 4, 3200 J).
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
duration = 1.6
dt = "auto"
gravity = 0.0
impact_speed = 0.5
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.1
crushing_pressure = 2.0e5
[materials.steel]
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3
restitution = 0.3
friction = 0.1
[structure]
model = "rigid"
cylinder = { diameter = 1.0, height = 1.0, base_z = -0.5, elements = 300 }
material = "steel"
thickness = 0.02
[[ice]]
kind = "level"
material = "ice"
region = { x = [-2.1, -0.5], y = [-0.1, 0.1] }
thickness = 0.2
layers = 1
velocity = [0.5, 0.0, 0.0]
pusher = { velocity = [0.5, 0.0, 0.0] }
)";
}  // namespace

TEST(CrushedThrough, CellsLeaveInsteadOfPassingTheSkin) {
  const auto dir = test::fresh_dir("extrusion");
  const app::Scene scene = app::read_scene(test::write_file(dir / "s.toml", kScene), {});
  app::Simulation sim = app::prepare_simulation(scene, false);
  dem::DemSystem& sys = *sim.system;
  const std::size_t n0 = sys.particles().size();
  ASSERT_TRUE(sim.structure);
  while (sys.time() < scene.run.duration) {
    sim.step();
    ASSERT_LT(sim.structure->contacts->behind_skin(), 0) << "a centre passed the skin at t = " << sys.time();
  }
  // 0.8 m of travel past first contact at 0.2 m per cell: about 4 cells crushed through.
  const dem::EnergyReport e = sys.energy();
  const double R = 0.1, cap = 2.0e5 * 4.0 * R * R;
  if (std::getenv("BRASH_TEST_VERBOSE"))
    std::printf("extruded %lld of %zu, residual %g, external %g, dissipated %g, crushing %g, cap work %g\n",
                (long long)sim.extruded, n0, e.residual, e.external_work, e.dissipated, e.crushing,
                double(sim.extruded) * cap * R);
  EXPECT_GE(sim.extruded, 3);
  EXPECT_EQ(sys.particles().size(), n0 - std::size_t(sim.extruded));
  EXPECT_LT(std::abs(e.residual), 1e-3 * std::abs(e.external_work + e.dissipated)) << "balance";
  // Each extruded cell was crushed at the cap over a plastic overlap of R; the next one has begun.
  EXPECT_GE(e.crushing, double(sim.extruded) * cap * R * (1.0 - 1e-6));
  EXPECT_LT(e.crushing, double(sim.extruded + 1) * cap * R);
}
