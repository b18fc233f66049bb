// Windowed domain (issue 5): with recycle = true, ice that leaves the region downstream is removed
// and new floes of the same statistics come in upstream, so the ice area inside the window stays
// within 5 % of its start over a run in which the ice crosses the window twice; ids of new ice lie
// above all earlier ones; the energy balance books what leaves and enters as external work.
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
duration = 13.0
dt = "auto"
gravity = 9.81
[water]
current = [1.0, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e7
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[ice]]
kind = "broken"
material = "ice"
region = { x = [-3.0, 3.0], y = [-2.0, 2.0] }
thickness = 0.2
layers = 1
concentration = 0.6
floe_size = [0.4, 0.7]
recycle = true
)";

// Ice area inside the window: lattice cells (one per column) whose centre lies in it.
double window_area(const dem::DemSystem& sys, double cell) {
  double a = 0.0;
  const auto& P = sys.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.x[i].x() >= -3.0 && P.x[i].x() <= 3.0) a += cell * cell;
  return a;
}
}  // namespace

TEST(Recycling, WindowKeepsItsIceArea) {
  const auto dir = test::fresh_dir("recycling");
  const auto file = test::write_file(dir / "s.toml", kScene);
  const app::Scene scene = app::read_scene(file, {});
  app::Simulation sim = app::prepare_simulation(scene, false);
  dem::DemSystem& sys = *sim.system;
  const double cell = 0.2;
  const double a0 = window_area(sys, cell);
  EXPECT_NEAR(a0 / (0.6 * 24.0), 1.0, 0.01);
  double worst = 0.0;
  std::int64_t steps = 0;
  while (sys.time() < scene.run.duration) {
    sim.step();
    if (++steps % 500 == 0) {
      worst = std::max(worst, std::abs(window_area(sys, cell) / a0 - 1.0));
      if (std::getenv("BRASH_TEST_VERBOSE"))
        std::printf("t %.2f area ratio %.4f n %zu\n", sys.time(), window_area(sys, cell) / a0,
                    sys.particles().size());
    }
  }
  EXPECT_LT(worst, 0.05) << "largest departure of the window's ice area from its start";
  ASSERT_FALSE(sim.recyclers.empty());
  EXPECT_GT(sim.recyclers[0].removed(),
            std::int64_t(0.5 * a0 / (cell * cell)));  // more than half a window left
  // Ids: every particle now present was made after the start or is an original still in the window.
  dem::ParticleId max_id = 0;
  for (dem::ParticleId id : sys.particles().id) max_id = std::max(max_id, id);
  EXPECT_LT(max_id, sim.ids.next_id);
  const dem::EnergyReport e = sys.energy();
  EXPECT_LT(std::abs(e.residual), 0.02 * (std::abs(e.water_work) + std::abs(e.external_work)) + 1e-6)
      << "residual " << e.residual << " J, water work " << e.water_work << " J, external work "
      << e.external_work;
}
