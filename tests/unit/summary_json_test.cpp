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
  const auto file = test::write_file(dir / name, test::sphere_on_floor_scene(0.01, 1e-3, 0.0, 0.06));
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
