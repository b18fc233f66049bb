// Ice-load statistics (docs/design/PHYSICS.md §4) on synthetic signals with known answers, and the independence
// of the mean and maximum from the history interval on a real coupled run.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brash/app/analysis/statistics.h"
#include "brash_test_support.h"

using namespace brash;

TEST(Statistics, SineHasMeanOffsetAndPeaksAtAmplitude) {
  std::vector<double> t, x;
  for (int k = 1; k <= 10000; ++k) {
    t.push_back(1e-3 * k);
    x.push_back(3.0 + 2.0 * std::sin(2 * M_PI * 1e-3 * k));
  }
  const app::LoadStatistics s = app::load_statistics(t, x, x, 0.0);
  EXPECT_NEAR(s.mean, 3.0, 1e-12);
  EXPECT_NEAR(s.maximum, 5.0, 1e-12);
  EXPECT_NEAR(s.significant, 5.0, 1e-12);
  EXPECT_EQ(s.n_peaks, 9);  // 10 periods: 10 up-crossings after the first sample, 9 complete cycles
}

TEST(Statistics, SawtoothPeaksAreTheTeeth) {
  // Teeth rising from 0 to 0.99 in 100 samples; the mean 0.495; each peak 0.99.
  std::vector<double> t, x;
  for (int k = 0; k < 2000; ++k) {
    t.push_back(0.01 * (k + 1));
    x.push_back(0.01 * (k % 100));
  }
  const app::LoadStatistics s = app::load_statistics(t, x, x, 0.0);
  EXPECT_NEAR(s.mean, 0.495, 1e-12);
  EXPECT_NEAR(s.significant, 0.99, 1e-12);
  EXPECT_NEAR(s.maximum, 0.99, 1e-12);
  EXPECT_EQ(s.n_peaks, 19);
}

// Symmetric triangular cycles with peaks 1…9 in shuffled order: the highest third is {9, 8, 7}.
TEST(Statistics, KnownPeakSetGivesTheMeanOfTheHighestThird) {
  std::vector<int> heights{4, 9, 1, 7, 3, 8, 2, 6, 5};
  std::vector<double> x{-0.5};
  for (int p : heights)
    for (int k = 0; k < 40; ++k) {
      const double ph = k / 40.0;  // 0 → p → 0 → −p → 0
      x.push_back(ph < 0.25 ? 4 * ph * p : ph < 0.75 ? (2 - 4 * ph) * p : (4 * ph - 4) * p);
    }
  x.push_back(0.0);
  x.push_back(0.5);
  std::vector<double> t(x.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k + 1);
  const app::LoadStatistics s = app::load_statistics(t, x, x, 0.0);
  EXPECT_EQ(s.n_peaks, 9);
  EXPECT_NEAR(s.significant, 8.0, 1e-12);
  EXPECT_NEAR(s.maximum, 9.0, 1e-12);
  EXPECT_NEAR(s.mean, 0.0, 0.01);
}

TEST(Statistics, SpinUpIsExcludedAndEmptyWindowIsEmpty) {
  const std::vector<double> t{1, 2, 3, 4}, x{100, 1, 1, 1};
  const app::LoadStatistics s = app::load_statistics(t, x, x, 1.0);
  EXPECT_NEAR(s.mean, 1.0, 1e-15);
  EXPECT_NEAR(s.maximum, 1.0, 1e-15);
  EXPECT_EQ(app::load_statistics(t, x, x, 10.0).n_samples, 0);
}

// The same coupled run stored at two history intervals: identical mean (interval averages are
// impulse / interval) and maximum (interval maxima over every DEM step), as docs/design/PHYSICS.md §4 says.
TEST(Statistics, MeanAndMaximumDoNotDependOnTheHistoryInterval) {
  const auto dir = test::fresh_dir("stats_interval");
  const std::string scene = R"(
[run]
duration = 0.2
dt = 2e-5
gravity = 0.0
[output]
spin_up = 0.02
[materials.ice]
density = 910.0
youngs_modulus = 1e8
poisson_ratio = 0.33
restitution = 0.5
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
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [-0.34, 0.02, 0.0]
radius = 0.05
velocity = [1.0, 0.0, 0.0]
[[ice.spheres]]
position = [-0.45, -0.03, 0.1]
radius = 0.05
velocity = [1.0, 0.0, 0.0]
)";
  const auto file = test::write_file(dir / "s.toml", scene);
  std::vector<app::LoadStatistics> st;
  for (const char* interval : {"1e-4", "4e-4"}) {
    const auto out = dir / interval;
    const test::CommandResult r = test::run_brash(
        "run " + file.string() + " --set output.history_interval=" + interval + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const test::Dataset t = test::read_dataset(out / "history.h5", "/time");
    const test::Dataset f = test::read_dataset(out / "history.h5", "/ice_load/force");
    const test::Dataset m = test::read_dataset(out / "history.h5", "/ice_load/force_max");
    std::vector<double> fx, mx;
    for (std::size_t k = 0; k < t.values.size(); ++k) {
      fx.push_back(f.values[3 * k]);
      mx.push_back(m.values[3 * k]);
    }
    st.push_back(app::load_statistics(t.values, fx, mx, 0.02));
  }
  ASSERT_GT(std::abs(st[0].maximum), 0.0);
  EXPECT_NEAR(st[0].mean, st[1].mean, 1e-9 * std::abs(st[0].mean));
  EXPECT_EQ(st[0].maximum, st[1].maximum);
}

// Study statistics (issue 6): Student's t quantiles (Abramowitz & Stegun Table 26.10) and the 95 %
// interval of a mean; --vary values split at top-level commas.
#include "brash/app/analysis/study_statistics.h"

TEST(StudyStatistics, StudentQuantilesAndInterval) {
  EXPECT_NEAR(brash::app::student_t975(1), 12.706, 1e-3);
  EXPECT_NEAR(brash::app::student_t975(4), 2.776, 1e-3);
  EXPECT_NEAR(brash::app::student_t975(30), 2.042, 1e-3);
  EXPECT_NEAR(brash::app::student_t975(60), 2.000, 1e-3);   // table value 2.000
  EXPECT_NEAR(brash::app::student_t975(120), 1.980, 1e-3);  // table value 1.980
  const brash::app::MeanInterval m = brash::app::mean_interval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.half_width, 2.776 * std::sqrt(2.5) / std::sqrt(5.0), 1e-9);  // s² = 2.5
  EXPECT_TRUE(std::isnan(brash::app::mean_interval({7.0}).half_width));      // one seed: no interval
}

TEST(StudyStatistics, SplitsValuesAtTopLevelCommas) {
  const auto v = brash::app::split_top_level("0.05, [0.075, 0.0, 0.0],{ a = 1, b = 2 },\"x,y\"");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], "0.05");
  EXPECT_EQ(v[1], "[0.075, 0.0, 0.0]");
  EXPECT_EQ(v[2], "{ a = 1, b = 2 }");
  EXPECT_EQ(v[3], "\"x,y\"");
}

// The window [from, to]: a load of 2 on (1, 2] and 0 elsewhere on (0, 3], sampled every 0.1 s. Over
// [0.5, 2.5] the mean is 2·1/2 = 1 (the time-weighted average, intervals cut at both ends: a window
// end inside an interval counts only that interval's part); over [1.25, 1.75] it is 2; the maximum
// is taken from the intervals overlapping the window only.
TEST(Statistics, WindowFromTo) {
  std::vector<double> t, x;
  for (int k = 0; k < 30; ++k) {
    t.push_back(0.1 * (k + 1));
    x.push_back(t.back() > 1.0 + 1e-9 && t.back() <= 2.0 + 1e-9 ? 2.0 : 0.0);
  }
  std::vector<double> mx = x;
  mx[28] = 7.0;  // a spike at (2.8, 2.9], outside both windows
  app::LoadStatistics s = app::load_statistics(t, x, mx, 0.5, 2.5);
  EXPECT_NEAR(s.mean, 1.0, 1e-12);
  EXPECT_NEAR(s.window, 2.0, 1e-12);
  EXPECT_EQ(s.maximum, 2.0);
  s = app::load_statistics(t, x, mx, 1.25, 1.75);
  EXPECT_NEAR(s.mean, 2.0, 1e-12);
  EXPECT_NEAR(s.window, 0.5, 1e-12);
  s = app::load_statistics(t, x, mx, 0.5);
  EXPECT_EQ(s.maximum, 7.0) << "no end: to the end of the series";
}
