// Chung & Ooi (2011), "Benchmark tests for verifying discrete element modelling codes at particle
// impact level", Granular Matter 13:643–656, tests 1–3, run as scenes through `brash run` and read
// back from history.h5. Closed forms (docs/design/VERIFICATION.md):
//   δmax = (15 m* v² / (16 E* √R*))^{2/5},  Fmax = 4/3 E* √R* δmax^{3/2},  t_c = 2.9432 δmax / v.
// Tolerance: 1 % (docs/design/VERIFICATION.md; dt ≤ t_c/200, every step sampled, contact ends interpolated).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "brash_test_support.h"

using namespace brash;

namespace {

struct Hertz {
  double delta_max, f_max, t_c;
};

Hertz closed_form(double m_star, double e_star, double r_star, double v) {
  Hertz h;
  h.delta_max = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  h.f_max = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(h.delta_max, 1.5);
  h.t_c = 2.9432 * h.delta_max / v;
  return h;
}

struct Measured {
  double delta_max = 0, f_max = 0, t_c = 0, rebound = 0;
};

// overlap(k) from the monitored positions; force of particle 0; contact start/end by interpolation.
template <class OverlapFn>
Measured measure(const std::filesystem::path& h5, OverlapFn overlap_of_row, double v_in, int axis) {
  const test::Dataset t = test::read_dataset(h5, "/time");
  const test::Dataset x = test::read_dataset(h5, "/particles/position");
  const test::Dataset f = test::read_dataset(h5, "/particles/force");
  const test::Dataset v = test::read_dataset(h5, "/particles/velocity");
  const std::size_t n = t.values.size(), k = x.dims[1];
  std::vector<double> d(n);
  Measured m;
  for (std::size_t r = 0; r < n; ++r) {
    d[r] = overlap_of_row(&x.values[r * k * 3]);
    m.delta_max = std::max(m.delta_max, d[r]);
    const double* fr = &f.values[r * k * 3];
    m.f_max = std::max(m.f_max, std::sqrt(fr[0] * fr[0] + fr[1] * fr[1] + fr[2] * fr[2]));
  }
  double t_start = -1, t_end = -1;
  for (std::size_t r = 1; r < n; ++r) {
    if (t_start < 0 && d[r - 1] <= 0 && d[r] > 0) t_start = test::crossing_time(t.values, d, r);
    if (t_start >= 0 && d[r - 1] > 0 && d[r] <= 0) {
      t_end = test::crossing_time(t.values, d, r);
      break;
    }
  }
  EXPECT_GT(t_start, 0.0);
  EXPECT_GT(t_end, t_start) << "the contact did not end within the run";
  m.t_c = t_end - t_start;
  m.rebound = std::abs(v.values[(n - 1) * k * 3 + axis]) / v_in;
  return m;
}

void expect_within(double got, double want, double rel, const char* what) {
  EXPECT_NEAR(got, want, rel * std::abs(want)) << what << ": got " << got << ", expected " << want;
}

struct Case1 {
  const char* name;
  double e, nu, rho;
  double delta_pub, f_pub, t_pub;  // Chung & Ooi's published values
};

// Runs a Chung & Ooi scene with the case's elastic constants into a fresh directory.
std::filesystem::path run_with_material(const std::string& scene, const std::string& tag, const Case1& c) {
  const auto dir = test::fresh_dir(tag + c.name);
  std::ostringstream args;
  args << "run " << (test::scenes_dir() / scene).string() << " -o " << dir.string()
       << " --set materials.sphere.youngs_modulus=" << c.e << " --set materials.sphere.poisson_ratio=" << c.nu
       << " --set materials.sphere.density=" << c.rho;
  const test::CommandResult r = test::run_brash(args.str());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

// Peak overlap, peak force and contact duration against Hertz's closed form and the published values.
void expect_hertz_and_published(const Measured& got, const Hertz& h, const Case1& c) {
  expect_within(got.delta_max, h.delta_max, 0.01, "peak overlap");
  expect_within(got.f_max, h.f_max, 0.01, "peak force");
  expect_within(got.t_c, h.t_c, 0.01, "contact duration");
  expect_within(got.delta_max, c.delta_pub, 0.01, "peak overlap vs Chung & Ooi");
  expect_within(got.f_max, c.f_pub, 0.01, "peak force vs Chung & Ooi");
  expect_within(got.t_c, c.t_pub, 0.01, "contact duration vs Chung & Ooi");
}

}  // namespace

class ChungOoiTest1 : public ::testing::TestWithParam<Case1> {};

TEST_P(ChungOoiTest1, TwoSpheresHeadOn) {
  const Case1 c = GetParam();
  const auto dir = run_with_material("chung_ooi_1.toml", "chung_ooi_1_", c);
  if (HasFailure()) return;
  const double R = 0.010, m = c.rho * 4.0 / 3.0 * M_PI * R * R * R;
  const Hertz h = closed_form(0.5 * m, c.e / (2.0 * (1.0 - c.nu * c.nu)), 0.5 * R, 20.0);
  const Measured got = measure(
      dir / "history.h5", [&](const double* x) { return 2 * R - (x[3] - x[0]); }, 20.0, 0);
  expect_hertz_and_published(got, h, c);
}

INSTANTIATE_TEST_SUITE_P(Materials, ChungOoiTest1,
                         ::testing::Values(Case1{"glass", 48e9, 0.20, 2800, 274.1e-6, 10.70e3, 40.34e-6},
                                           Case1{"limestone", 20e9, 0.25, 2500, 368.3e-6, 7.108e3, 54.20e-6}),
                         [](const auto& pinfo) { return std::string(pinfo.param.name); });

class ChungOoiTest2 : public ::testing::TestWithParam<Case1> {};

TEST_P(ChungOoiTest2, SphereOnRigidPlane) {
  const Case1 c = GetParam();
  const auto dir = run_with_material("chung_ooi_2.toml", "chung_ooi_2_", c);
  if (HasFailure()) return;
  const double R = 0.10, m = c.rho * 4.0 / 3.0 * M_PI * R * R * R;
  const Hertz h = closed_form(m, c.e / (1.0 - c.nu * c.nu), R, 0.2);
  const Measured got = measure(
      dir / "history.h5", [&](const double* x) { return R - x[2]; }, 0.2, 2);
  expect_hertz_and_published(got, h, c);
  expect_within(got.rebound, 1.0, 0.005, "elastic rebound");
}

INSTANTIATE_TEST_SUITE_P(Materials, ChungOoiTest2,
                         ::testing::Values(Case1{"aluminium", 70e9, 0.30, 2699, 49.72e-6, 11.37e3, 731.6e-6},
                                           Case1{"magnesium", 40e9, 0.35, 1800, 52.12e-6, 7.233e3, 767.0e-6}),
                         [](const auto& pinfo) { return std::string(pinfo.param.name); });

struct Case3 {
  const char* law;
  double e;
};

class ChungOoiTest3 : public ::testing::TestWithParam<Case3> {};

// Rebound speed ratio = e within 0.5 % for both laws (clipped-force mapping of docs/design/PHYSICS.md §1.1).
TEST_P(ChungOoiTest3, ReboundRatioEqualsRestitution) {
  const Case3 c = GetParam();
  const std::string tag = std::string(c.law) + "_" + std::to_string(int(c.e * 10));
  const auto dir = test::fresh_dir("chung_ooi_3_" + tag);
  const bool linear = std::string(c.law) == "linear";
  std::ostringstream args;
  args << "run " << (test::scenes_dir() / "chung_ooi_3.toml").string() << " -o " << dir.string()
       << " --set contact.law=" << c.law << " --set contact.pair.0.restitution=" << c.e
       << (linear ? " --set run.dt=5e-9 --set output.history_interval=5e-9" : "");
  const test::CommandResult r = test::run_brash(args.str());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double R = 0.0025;
  const Measured got = measure(
      dir / "history.h5", [&](const double* x) { return R - x[2]; }, 3.9, 2);
  expect_within(got.rebound, c.e, 0.005, "rebound speed ratio");
  if (!linear && c.e == 1.0) {
    const double m = 4000.0 * 4.0 / 3.0 * M_PI * R * R * R;
    const Hertz h = closed_form(m, 380e9 / (1 - 0.23 * 0.23), R, 3.9);
    expect_within(got.f_max, h.f_max, 0.01, "peak force");
    expect_within(got.t_c, h.t_c, 0.01, "contact duration");
    expect_within(got.f_max, 615.4, 0.01, "peak force vs Chung & Ooi");
    expect_within(got.t_c, 6.104e-6, 0.01, "contact duration vs Chung & Ooi");
  }
}

INSTANTIATE_TEST_SUITE_P(Restitution, ChungOoiTest3,
                         ::testing::Values(Case3{"hertz", 0.2}, Case3{"hertz", 0.4}, Case3{"hertz", 0.6},
                                           Case3{"hertz", 0.8}, Case3{"hertz", 1.0}, Case3{"linear", 0.2},
                                           Case3{"linear", 0.4}, Case3{"linear", 0.6}, Case3{"linear", 0.8},
                                           Case3{"linear", 1.0}),
                         [](const auto& pinfo) {
                           return std::string(pinfo.param.law) + "_e" +
                                  std::to_string(int(pinfo.param.e * 10));
                         });
