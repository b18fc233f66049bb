// Stability at the extremes of the DEM core (issue "Foundation", docs/design/PHYSICS.md §1.4):
// - dt = 0.9 × dt_crit stays bounded; a dt above dt_crit is refused by `check` and `run` unless forced;
// - a 100 m/s impact and a 50 % initial overlap give no NaN;
// - negative radius, ν ≥ 0.5 and e outside (0, 1] are errors that name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "brash/dem/dem_system.h"
#include "brash_test_support.h"

using namespace brash;

namespace {

const std::string kPair = R"(
[run]
duration = 2e-3
gravity = 0.0
[output]
history_interval = 1e-5
monitor_particles = [0, 1]
[materials.ice]
density = 910.0
youngs_modulus = 1e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [-0.0101, 0.0, 0.0]
radius = 0.01
velocity = [VEL, 0.0, 0.0]
[[ice.spheres]]
position = [POS, 0.0, 0.0]
radius = 0.01
velocity = [-VEL, 0.0, 0.0]
)";

std::string pair_scene(double vel, double pos) {
  std::string s = kPair;
  auto rep = [&](const std::string& a, const std::string& b) {
    for (std::size_t p; (p = s.find(a)) != std::string::npos;) s.replace(p, a.size(), b);
  };
  std::ostringstream v, x;
  v << vel;
  x << pos;
  std::string neg = "-";
  neg += v.str();  // not "-" + v.str(): GCC 12 warns falsely on that form (-Wrestrict, GCC bug 105329)
  rep("-VEL", neg);
  rep("VEL", v.str());
  rep("POS", x.str());
  return s;
}

void expect_all_finite(const std::filesystem::path& h5) { EXPECT_EQ(test::first_non_finite(h5), ""); }

}  // namespace

// A bed of touching spheres on a floor, with gravity and random velocities, stepped at 0.9 dt_crit
// for 20,000 steps: mechanical energy never exceeds its start (damped contacts only remove energy).
TEST(Extremes, NinetyPercentOfCriticalStepStaysBounded) {
  using namespace brash::dem;
  Material ice{"ice", 910.0, 1e9, 0.33, 0.3, 0.3, false, -5};
  Material floor{"floor", 7800, 0, 0, 0.3, 0.3, true, -5};
  DemSettings s;
  DemSystem sys({ice, floor}, s);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const double r = 0.05, m = 910 * 4.0 / 3.0 * M_PI * r * r * r;
  int id = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 2; ++k) {
        SphereInit p;
        p.id = id++;
        p.position = Vec3(2 * r * i, 2 * r * j, r + 2 * r * k);
        p.velocity = Vec3(u(rng), u(rng), u(rng));
        p.radius = r;
        p.mass = m;
        p.inertia = 0.4 * m * r * r;
        sys.add_sphere(p);
      }
  sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitZ(), 1});
  sys.initialize();
  const TimeStepEstimate est = sys.estimate_time_step(0.1);
  sys.set_dt(0.9 * est.dt_crit);
  const double e0 = sys.energy().mechanical();
  double worst = e0;
  for (int step = 0; step < 20000; ++step) {
    sys.step();
    if (step % 100 == 0) {
      const EnergyReport e = sys.energy();
      ASSERT_TRUE(std::isfinite(e.mechanical()));
      worst = std::max(worst, e.mechanical());
    }
  }
  EXPECT_LE(worst, e0 + 1e-3 * std::abs(e0)) << "energy grew at 0.9 dt_crit";
}

TEST(Extremes, StepAboveCriticalIsRefusedUnlessForced) {
  const auto dir = test::fresh_dir("extremes_dt");
  const auto file = test::write_file(dir / "scene.toml", pair_scene(1.0, 0.0101) + "");
  const std::string over = " --set run.dt=1e-3";
  test::CommandResult c = test::run_brash("check " + file.string() + over);
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_NE(c.output.find("run.dt"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("exceeds the critical time step"), std::string::npos) << c.output;
  c = test::run_brash("run " + file.string() + over + " -o " + (dir / "a").string());
  EXPECT_EQ(c.exit_code, 2) << c.output;
  c = test::run_brash("check " + file.string() + over + " --force-dt");
  EXPECT_EQ(c.exit_code, 0) << c.output;
  c = test::run_brash("run " + file.string() + over + " --force-dt -o " + (dir / "b").string());
  EXPECT_TRUE(c.exit_code == 0 || c.exit_code == 3) << c.output;
  c = test::run_brash("run " + file.string() + over + " --set run.force_dt=true -o " + (dir / "c").string());
  EXPECT_TRUE(c.exit_code == 0 || c.exit_code == 3) << c.output;
}

TEST(Extremes, HundredMetresPerSecondImpactGivesNoNaN) {
  const auto dir = test::fresh_dir("extremes_fast");
  const auto file = test::write_file(dir / "scene.toml", pair_scene(50.0, 0.0101));
  const test::CommandResult r = test::run_brash("run " + file.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_all_finite(dir / "out" / "history.h5");
  // The spheres separate again (momentum conserved, no sticking).
  const test::Dataset v = test::read_dataset(dir / "out" / "history.h5", "/particles/velocity");
  const std::size_t last = v.values.size() - 6;
  EXPECT_LT(v.values[last + 0], 0.0);
  EXPECT_GT(v.values[last + 3], 0.0);
  EXPECT_NEAR(v.values[last + 0] + v.values[last + 3], 0.0, 1e-9 * 50.0);
}

TEST(Extremes, HalfOverlapAtStartGivesNoNaN) {
  const auto dir = test::fresh_dir("extremes_overlap");
  // Centres 0.01 m apart: overlap 0.01 m = 50 % of R_i + R_j.
  const auto file = test::write_file(dir / "scene.toml", pair_scene(0.0, -0.0001));
  const test::CommandResult r = test::run_brash("run " + file.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_all_finite(dir / "out" / "history.h5");
}

TEST(Extremes, BadValuesNameTheKey) {
  const auto dir = test::fresh_dir("extremes_bad");
  const auto file = test::write_file(dir / "scene.toml", pair_scene(1.0, 0.0101));
  struct Bad {
    std::string set, key;
  } cases[] = {
      {"ice.0.spheres.1.radius=-0.01", "ice.0.spheres.1.radius"},
      {"materials.ice.poisson_ratio=0.5", "materials.ice.poisson_ratio"},
      {"materials.ice.poisson_ratio=0.7", "materials.ice.poisson_ratio"},
      {"materials.ice.restitution=0", "materials.ice.restitution"},
      {"materials.ice.restitution=1.01", "materials.ice.restitution"},
      {"materials.ice.restitution=-0.5", "materials.ice.restitution"},
  };
  for (const Bad& b : cases) {
    for (const char* cmd : {"check", "run"}) {
      const test::CommandResult r =
          test::run_brash(std::string(cmd) + " " + file.string() + " --set " + b.set +
                          (std::string(cmd) == "run" ? " -o " + (dir / "o").string() : std::string()));
      EXPECT_EQ(r.exit_code, 2) << b.set << ": " << r.output;
      EXPECT_NE(r.output.find(b.key), std::string::npos) << b.set << ": " << r.output;
    }
  }
}

// docs/design/PHYSICS.md §1.4: the critical step is re-estimated at neighbour rebuilds at 2 × the current
// largest speed; a sphere that starts at rest (auto impact speed 0.1 m/s) and falls 5 m onto a stiff
// floor with dt forced to the start-up estimate must be stopped with exit 3, naming time and step.
TEST(Extremes, RunStopsWhenTheCriticalStepDropsBelowDt) {
  const auto dir = test::fresh_dir("extremes_reestimate");
  const std::string scene = R"(
[run]
duration = 1.2
dt_safety = 1.0
[output]
history_interval = 1e-3
[materials.ice]
density = 910.0
youngs_modulus = 1e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[materials.floor]
density = 2400.0
rigid = true
restitution = 0.3
friction = 0.2
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "floor"
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [0.0, 0.0, 5.0]
radius = 0.05
)";
  const auto file = test::write_file(dir / "scene.toml", scene);
  // dt = "auto" with safety 1 would also be capped by t_c/20; take exactly the start-up dt_crit.
  test::CommandResult c = test::run_brash("check " + file.string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const std::size_t at = c.output.find("dt_crit           ");
  ASSERT_NE(at, std::string::npos);
  const double dt_crit = std::stod(c.output.substr(at + 18, 20));
  std::ostringstream set;
  set << " --set run.dt=" << 0.95 * dt_crit;
  const test::CommandResult r =
      test::run_brash("run " + file.string() + set.str() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("exceeds the current critical step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step "), std::string::npos) << r.output;
  // What was written before the stop is kept and readable.
  EXPECT_TRUE(test::has_dataset(dir / "out" / "history.h5", "/time"));
}
