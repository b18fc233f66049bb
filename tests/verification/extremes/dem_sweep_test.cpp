// Stability at the extremes, DEM contacts (issue 7): an oblique impact of two spheres (offset by half
// a radius, so friction acts) swept over the corners of the ranges users push: Young's modulus 10⁶
// and 10¹¹ Pa, impact speed 10⁻³ and 10 m/s, (friction, restitution) = (0, 1) and (1, 0.05), and
// dt = 0.5 and 0.9 of the dt_crit that `check` prints. Each run must finish (exit 0) with every
// history value finite, the spheres separating again (no pass-through: the normal relative velocity
// reversed), momentum conserved to round-off, and the energy bounded: no energy created beyond the
// integrator's error at these few steps per contact (0.5–0.9·dt_crit is 3–6 steps per Hertz
// contact; measured kinetic energy after an elastic impact 0.25–1.4 % above the one before: bound
// 3 %), and the balance residual below 10 % of the impact energy for e = 1 and below 50 % for
// e = 0.05, where it is the first-order bookkeeping of the dashpot's dissipation at so few steps
// (docs/physics-choices.md §22; measured 11–15 % at 0.5·dt_crit, 33–36 % at 0.9·dt_crit), not
// energy the spheres gain.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "brash_test_support.h"

using namespace brash;

namespace {

struct Case {
  double E, v, mu, e, f;
};

std::string scene(const Case& c, double duration) {
  std::ostringstream s;
  s.precision(17);
  s << "[run]\nduration = " << duration << "\ngravity = 0.0\nimpact_speed = " << c.v
    << "\n[output]\nhistory_interval = " << duration / 400.0 << "\nmonitor_particles = [0, 1]\n"
    << "[materials.ice]\ndensity = 910.0\nyoungs_modulus = " << c.E
    << "\npoisson_ratio = 0.33\nrestitution = " << c.e << "\nfriction = " << c.mu
    << "\n[[ice]]\nkind = \"spheres\"\nmaterial = \"ice\"\n"
    << "[[ice.spheres]]\nposition = [" << -(std::sqrt(0.02 * 0.02 - 0.005 * 0.005) + 1e-7)
    << ", 0.005, 0.0]\nradius = 0.01\nvelocity = [" << c.v << ", 0.0, 0.0]\n"
    << "[[ice.spheres]]\nposition = [0.0, 0.0, 0.0]\nradius = 0.01\n";
  return s.str();
}

// Hertz contact time of the head-on impact (Johnson 1985): 2.87·(m*²/(R*·E*²·v))^(1/5).
double contact_time(const Case& c) {
  const double m = 910.0 * 4.0 / 3.0 * M_PI * 1e-6, m_star = 0.5 * m, r_star = 0.005;
  const double e_star = c.E / (2.0 * (1.0 - 0.33 * 0.33));
  return 2.87 * std::pow(m_star * m_star / (r_star * e_star * e_star * c.v), 0.2);
}

}  // namespace

TEST(ExtremesDem, ImpactsAtTheCornersOfTheRanges) {
  int n = 0;
  for (double E : {1e6, 1e11})
    for (double v : {1e-3, 10.0})
      for (auto [mu, e] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.05}})
        for (double f : {0.5, 0.9}) {
          const Case c{E, v, mu, e, f};
          std::ostringstream tag;
          tag << "E=" << E << " v=" << v << " mu=" << mu << " e=" << e << " dt=" << f << "·dt_crit";
          const double duration = 1e-7 / v + 3.0 * contact_time(c);  // the gap, then three contact times
          const std::filesystem::path dir = test::fresh_dir("extremes_dem_" + std::to_string(n++));
          const std::filesystem::path file = test::write_file(dir / "s.toml", scene(c, duration));
          const test::CommandResult chk = test::run_brash("check " + file.string());
          ASSERT_EQ(chk.exit_code, 0) << tag.str() << "\n" << chk.output;
          const double dt_crit = test::printed_dt_crit(chk.output);
          ASSERT_TRUE(std::isfinite(dt_crit)) << chk.output;
          std::ostringstream dt;
          dt.precision(17);
          dt << f * dt_crit;
          const test::CommandResult r = test::run_brash("run " + file.string() + " --set run.dt=" + dt.str() +
                                                        " -o " + (dir / "out").string());
          ASSERT_EQ(r.exit_code, 0) << tag.str() << "\n" << r.output;
          const std::filesystem::path h5 = dir / "out" / "history.h5";
          ASSERT_EQ(test::first_non_finite(h5), "") << tag.str();
          const test::Dataset vel = test::read_dataset(h5, "/particles/velocity");
          const test::Dataset pos = test::read_dataset(h5, "/particles/position");
          const test::Dataset res = test::read_dataset(h5, "/energy/residual");
          const test::Dataset ke = test::read_dataset(h5, "/energy/kinetic");
          const double m = 910.0 * 4.0 / 3.0 * M_PI * 1e-6, ke0 = 0.5 * m * v * v;
          const std::size_t rows = res.values.size(), last = 6 * (rows - 1);
          double worst = 0.0;
          for (double x : res.values) worst = std::max(worst, std::abs(x));
          EXPECT_LT(worst, (e == 1.0 ? 0.10 : 0.50) * ke0)
              << tag.str() << ": worst residual " << worst / ke0 << " of the impact energy";
          for (std::size_t k = rows / 2; k < rows; ++k) EXPECT_LE(ke.values[k], 1.03 * ke0) << tag.str();
          // Separating: relative velocity along the line of centres positive at the end.
          double nrm[3], dv[3], nn = 0.0, along = 0.0;
          for (int k = 0; k < 3; ++k) {
            nrm[k] = pos.values[last + 3 + k] - pos.values[last + k];
            dv[k] = vel.values[last + 3 + k] - vel.values[last + k];
            nn += nrm[k] * nrm[k];
          }
          for (int k = 0; k < 3; ++k) along += dv[k] * nrm[k] / std::sqrt(nn);
          EXPECT_GT(along, 0.0) << tag.str() << ": the spheres did not separate";
          for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(vel.values[last + k] + vel.values[last + 3 + k], k == 0 ? v : 0.0, 1e-9 * v)
                << tag.str();
        }
}
