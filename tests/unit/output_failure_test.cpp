// A write that fails stops `brash run` with exit 4 and one line naming the file, the time reached
// and what is kept (docs/design/INTERFACE.md "Exit codes"); the history written so far stays
// readable. Two failures a user meets: a full disk (a file-size limit, `ulimit -f`, makes every
// write past it fail as a full disk does) and the output directory removed during the run.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "brash/app/output/h5.h"
#include "brash_test_support.h"

using namespace brash;

namespace {

// A sphere bouncing on a floor; monitored, so each sample is a few hundred bytes.
std::string scene(double vtk_interval, double duration) {
  return test::sphere_on_floor_scene(duration, 1e-2, vtk_interval);
}

// The output's lines that are not progress reports.
std::vector<std::string> error_lines(const std::string& out) {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);)
    if (l.find("error") != std::string::npos || l.find("HDF5") != std::string::npos ||
        l.find("#0") != std::string::npos)
      lines.push_back(l);
  return lines;
}

// The history is readable, its rows finite and in time order, up to the time the message gives.
void expect_readable_history(const std::filesystem::path& h5, const std::string& message) {
  const test::Dataset t = test::read_dataset(h5, "/time");
  ASSERT_FALSE(t.values.empty()) << "no samples kept";
  for (std::size_t k = 1; k < t.values.size(); ++k) ASSERT_GT(t.values[k], t.values[k - 1]);
  EXPECT_EQ(test::first_non_finite(h5), "");
  const std::size_t at = message.find("readable, to t = ");
  ASSERT_NE(at, std::string::npos) << message;
  const double kept = std::stod(message.substr(at + 17));
  EXPECT_NEAR(t.values.back(), kept, 1e-9) << message;
}

}  // namespace

TEST(OutputFailure, FullDiskStopsWithExit4AndKeepsTheHistory) {
  const auto dir = test::fresh_dir("output_full_disk");
  const auto file = test::write_file(dir / "s.toml", scene(0.0, 100.0));
  const auto out = dir / "out";
  // 2 MiB for every file the run writes (its history reaches 2.2 MB); SIGXFSZ ignored so a write past
  // it fails with EFBIG.
  const std::string cmd = "bash -c 'ulimit -f 2048; trap \"\" XFSZ; exec " + std::string(BRASH_EXECUTABLE) +
                          " run " + file.string() + " -o " + out.string() + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 4) << output;
  const std::vector<std::string> lines = error_lines(output);
  ASSERT_EQ(lines.size(), 1u) << output;  // one line, no library error stack
  const std::string& line = lines[0];
  EXPECT_EQ(line.rfind("brash: error: ", 0), 0u) << line;
  EXPECT_NE(line.find((out / "history.h5").string()), std::string::npos) << line;
  EXPECT_NE(line.find("stopped at t = "), std::string::npos) << line;
  EXPECT_EQ(output.find("infinite loop"), std::string::npos) << output;
  EXPECT_EQ(output.find("internal error"), std::string::npos) << output;
  expect_readable_history(out / "history.h5", line);
  EXPECT_GT(test::read_dataset(out / "history.h5", "/time").values.size(), 100u);
}

TEST(OutputFailure, RemovedOutputDirectoryStopsWithExit4) {
  const auto dir = test::fresh_dir("output_removed_dir");
  const auto file = test::write_file(dir / "s.toml", scene(0.01, 30.0));
  const auto out = dir / "out";
  // Start the run, wait for its first VTK frames, take the VTK directory away (a rename is atomic:
  // `rm -rf` can lose the race with the frame being written), then delete it.
  const std::string vtk = (out / "vtk").string();
  const std::string cmd = "(" + std::string(BRASH_EXECUTABLE) + " run " + file.string() + " -o " +
                          out.string() + " & pid=$!; for i in $(seq 1 600); do [ -f " + vtk +
                          "/particles_00002.vtu ] && break; sleep 0.05; done; mv " + vtk + " " + vtk +
                          ".gone; rm -rf " + vtk + ".gone; wait $pid; echo EXIT=$?) 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  pclose(p);
  EXPECT_NE(output.find("EXIT=4"), std::string::npos) << output;
  const std::vector<std::string> lines = error_lines(output);
  ASSERT_EQ(lines.size(), 1u) << output;
  EXPECT_NE(lines[0].find((out / "vtk").string()), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("kept: "), std::string::npos) << lines[0];
  expect_readable_history(out / "history.h5", lines[0]);
}

// The HDF5 layer's own errors name the file and the operation, and reading what is not there is
// an error, not a silent zero.
TEST(OutputFailure, H5ErrorsNameTheFileAndTheObject) {
  const auto dir = test::fresh_dir("output_h5_errors");
  const auto file = dir / "a.h5";
  {
    h5::File f = h5::File::create(file);
    f.write("/group/values", std::vector<double>{1.0, 2.0}).set_attribute("units", std::string("m"));
    f.set_attribute("scene", std::string("name with \"quotes\" and ü"));
    f.close();
  }
  const h5::File f = h5::File::open(file);
  EXPECT_EQ(f.dataset("/group/values").read_doubles(), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(f.dataset("/group/values").string_attribute("units"), "m");
  EXPECT_EQ(f.string_attribute("scene"), "name with \"quotes\" and ü");
  try {
    (void)f.dataset("/group/missing");
    FAIL() << "no error for a missing dataset";
  } catch (const h5::Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/group/missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)f.double_attribute("nothing"), h5::Error);
  EXPECT_THROW((void)h5::File::open(dir / "absent.h5"), h5::Error);
}
