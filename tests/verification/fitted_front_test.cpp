// front = "fit" (docs/physics-choices.md "Fitted front"): a level sheet wrapped around a cylinder,
// generated on the lattice, meets the skin with gaps of up to a cell; fitted, every row that faces
// the cylinder has its front cell 0.025 R off the skin (within [0, 0.05 R]), no two spheres overlap,
// the bonds are the same pairs, and cells ten or more cells behind a front are where the lattice put
// them. Bad uses are refused with the body's file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"
#include "brash_test_support.h"

using namespace brash;

namespace {
std::string scene_text(const std::string& front, const std::string& structure = "cylinder") {
  std::string s = R"(
[run]
duration = 0.01
dt = "auto"
gravity = 0.0
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.1
[materials.steel]
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3
restitution = 0.3
friction = 0.1
)";
  if (structure == "cylinder") {
    s += R"(
[structure]
model = "rigid"
cylinder = { diameter = 2.0, height = 1.0, base_z = -0.5, elements = 400 }
material = "steel"
thickness = 0.02
)";
  }
  s += R"(
[[ice]]
kind = "level"
material = "ice"
region = { x = [-4.0, 0.0], y = [-1.6, 1.6] }
thickness = 0.2
layers = 2
velocity = [0.1, 0.0, 0.0]
front = ")" +
       front + "\"\n";
  return s;
}

struct Sheet {
  std::map<dem::ParticleId, dem::Vec3> x;
  std::size_t bonds = 0;
};
Sheet sheet(const std::string& front) {
  const auto dir = test::fresh_dir("fitted_front_" + front);
  const app::Scene scene = app::read_scene(test::write_file(dir / "s.toml", scene_text(front)), {});
  const app::Simulation sim = app::prepare_simulation(scene, false);
  Sheet s;
  const auto& P = sim.system->particles();
  for (std::size_t i = 0; i < P.size(); ++i) s.x[P.id[i]] = P.x[i];
  s.bonds = sim.system->bonds().size();
  return s;
}
}  // namespace

TEST(FittedFront, EveryRowFacingTheCylinderReachesItsSkin) {
  const double R = 0.05, skin = 1.0;
  const Sheet lattice = sheet("lattice"), fit = sheet("fit");
  ASSERT_EQ(lattice.x.size(), fit.x.size());
  EXPECT_EQ(lattice.bonds, fit.bonds);
  // The front cell of each row (y) that faces the cylinder, and its gap to the skin.
  auto fronts = [&](const Sheet& s) {
    std::map<long, double> gap;  // row → gap of its front-most sphere
    std::map<long, double> xf;
    for (const auto& [id, x] : s.x) {
      const long row = std::lround(x.y() / (2.0 * R) - 0.5);
      if (std::abs(x.y()) >= skin + R) continue;
      auto [it, fresh] = xf.try_emplace(row, x.x());
      if (!fresh && x.x() > it->second) it->second = x.x();
    }
    for (const auto& [row, x] : xf) {
      const double y = (row + 0.5) * 2.0 * R;
      gap[row] = std::hypot(x, y) - skin - R;
    }
    return gap;
  };
  const auto g_lattice = fronts(lattice), g_fit = fronts(fit);
  ASSERT_EQ(g_fit.size(), 20u) << "rows with |y| < 1.05 m";
  double worst_lattice = 0.0;
  for (const auto& [row, g] : g_lattice) worst_lattice = std::max(worst_lattice, g);
  EXPECT_GT(worst_lattice, 0.5 * R) << "the lattice leaves gaps (the case this key is for)";
  for (const auto& [row, g] : g_fit) {
    EXPECT_GE(g, -1e-12) << "row " << row;
    EXPECT_LE(g, 0.05 * R) << "row " << row;
  }
  // No overlap; far cells unmoved.
  std::vector<dem::Vec3> xs;
  for (const auto& [id, x] : fit.x) xs.push_back(x);
  double d_min = 1e9;
  for (std::size_t a = 0; a < xs.size(); ++a)
    for (std::size_t b = a + 1; b < xs.size(); ++b) d_min = std::min(d_min, (xs[a] - xs[b]).norm());
  EXPECT_GE(d_min, 2.0 * R * (1.0 - 1e-12));
  for (const auto& [id, x] : lattice.x) {
    if (x.x() >= -skin - 10.0 * 2.0 * R - 2.0 * R) continue;
    EXPECT_EQ(fit.x.at(id), x) << id;
  }
}

TEST(FittedFront, NeedsACylinderAndADrift) {
  const auto dir = test::fresh_dir("fitted_front_errors");
  auto error = [&](const std::string& text) {
    try {
      app::prepare_simulation(app::read_scene(test::write_file(dir / "e.toml", text), {}), false);
    } catch (const app::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error(scene_text("fit", "none"));
  EXPECT_NE(e.find("e.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("front = \"fit\" needs a [structure] cylinder"), std::string::npos) << e;
  std::string still = scene_text("fit");
  still.replace(still.find("velocity = [0.1, 0.0, 0.0]"), 26, "velocity = [0.0, 0.1, 0.0]");
  e = error(still);
  EXPECT_NE(e.find("needs a drift along x"), std::string::npos) << e;
  std::string bad = scene_text("fitted");
  e = error(bad);
  EXPECT_NE(e.find("front"), std::string::npos) << e;
}
