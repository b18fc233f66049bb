// The progress line of a run: after a restart, its rate and time left count only the steps made in
// this process (a restarted 3-layer run once showed 1.2e5 steps/s and 17 s left, counting the
// checkpoint's steps as if made in the first second).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "brash/app/cli/progress.h"

using namespace brash;

namespace {

struct Line {
  double rate = -1.0, left = -1.0;
};

// Runs a Progress from `first_step`, waits at least `wait`, reports step `step` and parses the line.
Line report(std::int64_t n_steps, std::int64_t first_step, std::int64_t step,
            std::chrono::milliseconds wait) {
  testing::internal::CaptureStderr();
  app::Progress p(10.0, n_steps, first_step);
  std::this_thread::sleep_for(wait);
  p.update(5.0, step, true);
  const std::string out = testing::internal::GetCapturedStderr();
  Line l;
  const std::size_t at = out.find("%), ");
  EXPECT_NE(at, std::string::npos) << out;
  if (at != std::string::npos) {
    EXPECT_EQ(std::sscanf(out.c_str() + at, "%%), %lf steps/s, %lf s left", &l.rate, &l.left), 2) << out;
  }
  return l;
}

}  // namespace

TEST(Progress, AfterARestartTheRateCountsOnlyThisProcesssSteps) {
  // Restarted at step 900,000 of 10,000,000; 50,000 steps made in at least 0.2 s: at most
  // 250,000 steps/s, so at least 9.05e6 / 2.5e5 = 36 s left. Counting the checkpoint's steps too
  // would give at least 950,000 / elapsed and, for any elapsed under 3.6 s, under 36 s left.
  const Line l = report(10'000'000, 900'000, 950'000, std::chrono::milliseconds(200));
  EXPECT_GT(l.rate, 0.0);
  EXPECT_LE(l.rate, 250'000.0 * 1.001);
  EXPECT_GE(l.left, 36.0 * 0.999);
}

TEST(Progress, FromTheStartTheRateCountsEveryStep) {
  // 950,000 steps from step 0 in at least 0.2 s: at most 4.75e6 steps/s; the time left is the
  // remaining steps at that rate, 9.05e6 / rate (printed to the second; the rate to 3 digits).
  const Line l = report(10'000'000, 0, 950'000, std::chrono::milliseconds(200));
  EXPECT_GT(l.rate, 0.0);
  EXPECT_LE(l.rate, 4.75e6 * 1.001);
  EXPECT_NEAR(l.left, 9.05e6 / l.rate, 0.5 + 6e-3 * l.left);
}
