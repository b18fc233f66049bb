// Exit codes of `brash run` (docs/design/INTERFACE.md): an unwritable output directory is bad input (2, naming
// output.dir); SIGINT and SIGTERM stop a run with 130 and 143 and leave a readable history.h5.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>

#include "brash_test_support.h"

using namespace brash;

namespace {
const std::string kLong = test::sphere_on_floor_scene(1000.0);
}  // namespace

TEST(ExitCodes, UnwritableOutputDirectoryIsBadInput) {
  const auto dir = test::fresh_dir("exit_unwritable");
  const auto file = test::write_file(dir / "s.toml", kLong);
  const test::CommandResult r = test::run_brash("run " + file.string() + " -o /proc/brash-cannot-write-here");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("output.dir"), std::string::npos) << r.output;
}

TEST(ExitCodes, SignalsStopTheRunAndKeepTheHistory) {
  const auto dir = test::fresh_dir("exit_signals");
  const auto file = test::write_file(dir / "s.toml", kLong);
  for (const auto& [sig, code] : {std::pair{"INT", 130}, std::pair{"TERM", 143}}) {
    const auto out = dir / sig;
    // Start the run, wait until its history file exists and one more second, then send the signal.
    const std::string cmd = "(" + std::string(BRASH_EXECUTABLE) + " run " + file.string() + " -o " +
                            out.string() + " & pid=$!; for i in $(seq 1 600); do [ -f " +
                            (out / "history.h5").string() + " ] && break; sleep 0.05; done; sleep 1; kill -" +
                            sig + " $pid; wait $pid; echo EXIT=$?) 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    std::string text;
    while (fgets(buf, sizeof buf, p)) text += buf;
    pclose(p);
    const std::size_t at = text.find("EXIT=");
    ASSERT_NE(at, std::string::npos) << text;
    EXPECT_EQ(std::stoi(text.substr(at + 5)), code) << sig << ": " << text;
    EXPECT_NE(text.find("stopped by signal"), std::string::npos) << text;
    EXPECT_TRUE(std::filesystem::exists(out / "checkpoint.h5")) << "the checkpoint comes before the exit";
    const test::Dataset t = test::read_dataset(out / "history.h5", "/time");
    EXPECT_GT(t.values.size(), 10u) << "history rows kept";
    const test::Dataset x = test::read_dataset(out / "history.h5", "/particles/position");
    EXPECT_EQ(x.dims[0], t.dims[0]);
  }
}
