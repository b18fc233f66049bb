// Ice-load statistics (docs/design/PHYSICS.md §4) on synthetic signals with known answers, and the independence
// of the mean and maximum from the history interval on a real coupled run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "brash/app/analysis/statistics.h"
#include "brash_test_support.h"

using namespace brash;

namespace {

// Triangular pulses on a zero baseline, each rising over 4 samples to its height h and falling over
// 4 (samples 0, h/4, h/2, 3h/4, h, 3h/4, h/2, h/4, 0), separated by `gap` samples of `chatter`
// alternating with 0. Interval ends t_k = k·dt.
struct Pulses {
  std::vector<double> t, x;
};
Pulses pulses(const std::vector<double>& heights, int gap, double chatter = 0.0, double dt = 0.01) {
  Pulses p;
  auto push = [&](double v) {
    p.x.push_back(v);
    p.t.push_back(dt * double(p.x.size()));
  };
  for (double h : heights) {
    for (int k = 0; k < gap; ++k) push(k % 2 ? chatter : 0.0);
    for (int k = 0; k <= 8; ++k) push(h * (1.0 - std::abs(k - 4) / 4.0));
  }
  for (int k = 0; k < gap; ++k) push(k % 2 ? chatter : 0.0);
  return p;
}

const std::vector<double> kHeights{40, 90, 10, 70, 30, 80, 20, 60, 50};

}  // namespace

// docs/design/PHYSICS.md §4 on nine pulses of known heights: the mean of the peaks is their mean
// (450/9 = 50), the significant load the mean of the highest three ((90 + 80 + 70)/3 = 80), the time
// mean the pulses' area over the window (each pulse 4·h·dt: 4·450·dt over 10·20 + 9·9 samples), the
// loaded fraction the samples above u = 0.05·90 = 4.5 (7 per pulse, 5 for h = 10). Exact to rounding.
TEST(Statistics, TriangularPulsesGiveTheMeanOfPeaksTopThirdAndTimeMean) {
  const Pulses p = pulses(kHeights, 20);
  std::vector<double> mx = p.x;
  for (double& v : mx) v *= 1.5;  // the interval maxima: the maximum is read from them
  const app::LoadStatistics s = app::load_statistics(p.t, p.x, mx, 0.0);
  const double n = double(p.x.size());
  ASSERT_EQ(n, 10 * 20 + 9 * 9);
  EXPECT_EQ(s.n_peaks, 9);
  EXPECT_NEAR(s.mean, 50.0, 1e-12);
  EXPECT_NEAR(s.significant, 80.0, 1e-12);
  EXPECT_NEAR(s.maximum, 135.0, 1e-12);
  EXPECT_NEAR(s.time_mean, 4.0 * 450.0 / n, 1e-12);
  EXPECT_NEAR(s.threshold, 4.5, 1e-12);
  EXPECT_NEAR(s.relative_threshold, 0.05, 0.0);
  EXPECT_NEAR(s.loaded_fraction, (8 * 7 + 5) / n, 1e-12);
  EXPECT_NEAR(s.window, 0.01 * n, 1e-12);
}

// Contact chatter between the pulses (3 N, below u = 4.5 N) is not a peak and leaves every peak
// statistic as it was; with a threshold below it (0.02·90 = 1.8 N) each chatter sample is a peak of
// its own, which is what the threshold is for.
TEST(Statistics, ChatterBelowTheThresholdIsNotAPeak) {
  const Pulses p = pulses(kHeights, 20, 3.0);
  app::LoadStatistics s = app::load_statistics(p.t, p.x, p.x, 0.0);
  EXPECT_EQ(s.n_peaks, 9);
  EXPECT_NEAR(s.mean, 50.0, 1e-12);
  EXPECT_NEAR(s.significant, 80.0, 1e-12);
  EXPECT_NEAR(s.time_mean, (4.0 * 450.0 + 10 * 10 * 3.0) / double(p.x.size()), 1e-12);
  s = app::load_statistics(p.t, p.x, p.x, 0.0, std::numeric_limits<double>::infinity(), 0.02);
  EXPECT_EQ(s.n_peaks, 9 + 10 * 10);
  EXPECT_NEAR(s.mean, (450.0 + 100 * 3.0) / 109.0, 1e-12);
  EXPECT_NEAR(s.significant, (90 + 80 + 70 + 60 + 50 + 40 + 30 + 20 + 10 + 27 * 3.0) / 36.0, 1e-12);
}

// An excursion cut by an end of the window counts with its part inside: the window starting at the
// top of the first pulse (h = 40, its peak sample t = 0.25) keeps the first peak; one starting after
// it drops it. A series that is never positive has no peaks and a zero mean.
TEST(Statistics, WindowEndsCutExcursionsAndAnUnloadedSeriesHasNoPeaks) {
  const Pulses p = pulses(kHeights, 20);
  app::LoadStatistics s = app::load_statistics(p.t, p.x, p.x, 0.245);
  EXPECT_EQ(s.n_peaks, 9);
  EXPECT_NEAR(s.mean, 50.0, 1e-12);
  s = app::load_statistics(p.t, p.x, p.x, 0.255);
  EXPECT_EQ(s.n_peaks, 9);
  EXPECT_NEAR(s.mean, (410.0 + 30.0) / 9.0, 1e-12)
      << "the first pulse's peak is now its sample after the top";
  s = app::load_statistics(p.t, p.x, p.x, 0.30);
  EXPECT_EQ(s.n_peaks, 8);
  EXPECT_NEAR(s.mean, 410.0 / 8.0, 1e-12);
  const std::vector<double> t{1, 2, 3}, zero{0.0, -1.0, 0.0};
  s = app::load_statistics(t, zero, zero, 0.0);
  EXPECT_EQ(s.n_peaks, 0);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.significant, 0.0);
  EXPECT_EQ(s.loaded_fraction, 0.0);
  EXPECT_NEAR(s.time_mean, -1.0 / 3.0, 1e-15);
}

// Fewer than three peaks: the significant load is the highest one.
TEST(Statistics, SignificantOfFewPeaksIsTheHighest) {
  const Pulses p = pulses({30, 60}, 10);
  const app::LoadStatistics s = app::load_statistics(p.t, p.x, p.x, 0.0);
  EXPECT_EQ(s.n_peaks, 2);
  EXPECT_NEAR(s.mean, 45.0, 1e-12);
  EXPECT_NEAR(s.significant, 60.0, 1e-12);
}

TEST(Statistics, SpinUpIsExcludedAndEmptyWindowIsEmpty) {
  const std::vector<double> t{1, 2, 3, 4}, x{100, 1, 1, 1};
  const app::LoadStatistics s = app::load_statistics(t, x, x, 1.0);
  EXPECT_NEAR(s.time_mean, 1.0, 1e-15);
  EXPECT_NEAR(s.mean, 1.0, 1e-15) << "one excursion, the whole window";
  EXPECT_NEAR(s.maximum, 1.0, 1e-15);
  EXPECT_EQ(app::load_statistics(t, x, x, 10.0).n_samples, 0);
}

// The same coupled run stored at two history intervals: identical time mean (interval averages are
// impulse / interval) and maximum (interval maxima over every DEM step), as docs/design/PHYSICS.md §4 says.
namespace {
// Two spheres striking the rigid 0.55 m cylinder at 1 m/s, 0.2 s.
const char* const kTwoSpheresOnACylinder = R"(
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
}  // namespace

TEST(Statistics, TimeMeanAndMaximumDoNotDependOnTheHistoryInterval) {
  const auto dir = test::fresh_dir("stats_interval");
  const std::string scene = kTwoSpheresOnACylinder;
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
  EXPECT_NEAR(st[0].time_mean, st[1].time_mean, 1e-9 * std::abs(st[0].time_mean));
  EXPECT_EQ(st[0].maximum, st[1].maximum);
}

// `brash stats --json` prints what summary.json holds; --threshold and statistics.peak_threshold are
// validated (0 < u < 1, exit 2 naming the key or option) and reach the statistics.
TEST(Statistics, StatsCommandAgreesWithSummaryAndValidatesTheThreshold) {
  const auto dir = test::fresh_dir("stats_command");
  const auto file = test::write_file(dir / "s.toml", kTwoSpheresOnACylinder);
  const auto out = dir / "out";
  test::CommandResult r =
      test::run_brash("run " + file.string() + " --set statistics.peak_threshold=0.2 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in).at("ice_load_statistics");
  EXPECT_DOUBLE_EQ(summary.at("peak_threshold").get<double>(), 0.2);
  const nlohmann::json x = summary.at("x");
  EXPECT_GE(x.at("peaks").get<int>(), 1);
  const test::Dataset t = test::read_dataset(out / "history.h5", "/time");
  const test::Dataset f = test::read_dataset(out / "history.h5", "/ice_load/force");
  double largest = 0.0;  // the largest interval average of F_x after spin-up (0.02 s)
  for (std::size_t k = 0; k < t.values.size(); ++k)
    if (t.values[k] > 0.02) largest = std::max(largest, f.values[3 * k]);
  EXPECT_NEAR(x.at("threshold").get<double>(), 0.2 * largest, 1e-12 * largest);
  EXPECT_GE(x.at("significant").get<double>(), x.at("mean").get<double>());
  EXPECT_GT(x.at("mean").get<double>(), x.at("time_mean").get<double>())
      << "brief impacts: peaks above the average";
  r = test::run_brash("stats " + (out / "history.h5").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output), summary) << r.output;
  r = test::run_brash("stats " + (out / "history.h5").string() + " --json --threshold 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json half = nlohmann::json::parse(r.output);
  EXPECT_DOUBLE_EQ(half.at("peak_threshold").get<double>(), 0.5);
  EXPECT_LE(half.at("x").at("peaks").get<int>(), x.at("peaks").get<int>());
  for (const char* bad : {"0", "1", "1.5", "-0.1"}) {
    r = test::run_brash("stats " + (out / "history.h5").string() + " --threshold " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("peak threshold"), std::string::npos) << r.output;
    r = test::run_brash("check " + file.string() + " --set statistics.peak_threshold=" + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("statistics.peak_threshold"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(0, 1)"), std::string::npos) << r.output;
  }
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
// [0.5, 2.5] the time mean is 2·1/2 = 1 (the time-weighted average, intervals cut at both ends: a window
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
  EXPECT_NEAR(s.time_mean, 1.0, 1e-12);
  EXPECT_NEAR(s.mean, 2.0, 1e-12) << "one peak, the plateau";
  EXPECT_NEAR(s.loaded_fraction, 0.5, 1e-12);
  EXPECT_NEAR(s.window, 2.0, 1e-12);
  EXPECT_EQ(s.maximum, 2.0);
  s = app::load_statistics(t, x, mx, 1.25, 1.75);
  EXPECT_NEAR(s.time_mean, 2.0, 1e-12);
  EXPECT_NEAR(s.window, 0.5, 1e-12);
  s = app::load_statistics(t, x, mx, 0.5);
  EXPECT_EQ(s.maximum, 7.0) << "no end: to the end of the series";
}
