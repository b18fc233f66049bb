// 1 vs 2 threads: identical histories, bit for bit (docs/design/ARCHITECTURE.md "Threads"): every pair force
// goes to its own slot, each particle sums its pairs in list order, reductions run over fixed
// blocks. 3,000 frictional spheres with rolling resistance, gravity and walls, through `brash run`.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <sstream>

#include "brash_test_support.h"

using namespace brash;

TEST(Threads, OneAndTwoThreadsGiveIdenticalHistories) {
  const auto dir = test::fresh_dir("threads");
  std::ostringstream scene;
  scene
      << "[run]\nduration = 0.02\ndt = 2e-5\n[output]\nhistory_interval = 1e-3\nmonitor_particles = [0, 17, 1234, 2999]\n"
      << "[materials.ice]\ndensity = 910.0\nyoungs_modulus = 1e7\npoisson_ratio = 0.33\nrestitution = 0.3\nfriction = 0.4\n"
      << "[materials.floor]\ndensity = 7800.0\nyoungs_modulus = 2e9\npoisson_ratio = 0.3\nrestitution = 0.5\nfriction = 0.3\n"
      << "[contact]\nrolling_friction = 0.05\n"
      << "[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\nmaterial = \"floor\"\n"
      << "[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\nmaterial = \"floor\"\n"
      << "[[ice]]\nkind = \"spheres\"\nmaterial = \"ice\"\n";
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 3000; ++i) {
    const int a = i % 15, b = (i / 15) % 20, c = i / 300;
    scene << "[[ice.spheres]]\nposition = [" << 0.011 + 0.0205 * a << ", " << 0.0205 * b << ", "
          << 0.0105 + 0.0205 * c << "]\nradius = 0.01\nvelocity = [" << u(rng) << ", " << u(rng) << ", "
          << u(rng) << "]\n";
  }
  const auto file = test::write_file(dir / "scene.toml", scene.str());
  for (int threads : {1, 2}) {
    const auto out = dir / std::string("t").append(std::to_string(threads));
    const test::CommandResult r = test::run_brash("run " + file.string() + " -o " + out.string() +
                                                  " --threads " + std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto names = test::dataset_names(dir / "t1" / "history.h5");
  ASSERT_GE(names.size(), 10u);
  for (const std::string& name : names) {
    if (!test::is_float_dataset(dir / "t1" / "history.h5", name)) continue;  // names, not series
    const test::Dataset a = test::read_dataset(dir / "t1" / "history.h5", name);
    const test::Dataset b = test::read_dataset(dir / "t2" / "history.h5", name);
    ASSERT_EQ(a.dims, b.dims) << name;
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t k = 0; k < a.values.size(); ++k) {
      ASSERT_EQ(std::memcmp(&a.values[k], &b.values[k], sizeof(double)), 0) << name << "[" << k << "]";
    }
  }
  // The run must have exercised contacts (elastic energy non-zero).
  const test::Dataset el = test::read_dataset(dir / "t1" / "history.h5", "/energy/elastic");
  EXPECT_GT(el.values.back(), 0.0);
}
