// summary.json is JSON whatever the scene is called: a file name with quotes, a backslash and
// non-ASCII letters comes back as written (nlohmann::json escapes it), and the statistics and
// counts read back as numbers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "brash_test_support.h"

using namespace brash;

TEST(SummaryJson, ASceneNameWithQuotesAndNonAsciiGivesValidJson) {
  const auto dir = test::fresh_dir("summary_json");
  const std::string name = "floe \"Ålesund\" ü\\ice.toml";
  const auto file = test::write_file(dir / name, R"(
[run]
duration = 0.01
dt = 1e-5
[materials.ice]
density = 910.0
youngs_modulus = 1e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "ice"
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [0.0, 0.0, 0.06]
radius = 0.05
)");
  const auto out = dir / "out";
  const test::CommandResult r = test::run_brash("run '" + file.string() + "' -o " +
                                                out.string());  // single quotes: the shell keeps the name
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);  // throws on invalid JSON
  EXPECT_EQ(j.at("scene").get<std::string>(), name);
  EXPECT_EQ(j.at("n_steps").get<std::int64_t>(), 1000);
  EXPECT_EQ(j.at("n_particles").get<std::int64_t>(), 1);
  EXPECT_DOUBLE_EQ(j.at("dt").get<double>(), 1e-5);
}
