// `brash view RUN_DIR` (docs/commands.md): writes RUN_DIR/view.py, a ParaView Python state that opens
// every VTK series the run wrote (particles as radius-scaled spheres coloured by speed, intact bonds,
// the structure warped by its displacement and coloured by contact pressure, the contacts, the water
// plane at the scene's level, the time series on the time line); it is valid Python. `--png` renders
// a frame through pvpython where ParaView's pvpython is found ($BRASH_PVPYTHON or PATH), and where it
// is not exits 5 naming what to install (the render itself is then skipped, with a message). A run
// directory without VTK frames is exit 2 naming the missing file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "brash_test_support.h"

using namespace brash;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool have_pvpython() {
  const char* env = std::getenv("BRASH_PVPYTHON");
  return (env && *env) || std::system("command -v pvpython >/dev/null 2>&1") == 0;
}

}  // namespace

TEST(ViewCommand, WritesAParaViewStateOfEverySeries) {
  const auto dir = test::fresh_dir("view_run");
  test::CommandResult r =
      test::run_brash("run " + (test::scenes_dir() / "broken_ice_pile.toml").string() +
                      " --set run.duration=0.2 --set output.vtk_interval=0.1 -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_brash("view " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string py = slurp(dir / "view.py");
  for (const char* s :
       {"from paraview.simple import", "series('particles')", "'radius'", "'velocity'", "series('bonds')",
        "'broken'", "series('structure')", "'displacement'", "'contact_pressure'", "series('contacts')",
        "Plane(registrationName='water'", "UpdateAnimationUsingDataTimeSteps", "SaveScreenshot"})
    EXPECT_NE(py.find(s), std::string::npos) << s;
  EXPECT_NE(py.find((std::filesystem::absolute(dir) / "vtk").string()), std::string::npos);
  const test::CommandResult c =
      test::run_command("/usr/bin/python3 -m py_compile " + (dir / "view.py").string());
  EXPECT_EQ(c.exit_code, 0) << c.output;

  const auto png = dir / "frame.png";
  r = test::run_brash("view " + dir.string() + " --png " + png.string());
  if (have_pvpython()) {
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_GT(std::filesystem::file_size(png), 10000u) << "a rendered frame";
  } else {
    EXPECT_EQ(r.exit_code, 5) << r.output;
    EXPECT_NE(r.output.find("--png needs ParaView's pvpython"), std::string::npos) << r.output;
    GTEST_SKIP() << "no pvpython here (set BRASH_PVPYTHON or install ParaView): the render is not tested";
  }
}

TEST(ViewCommand, ARunWithoutFramesIsAnInputError) {
  const auto dir = test::fresh_dir("view_no_frames");
  const test::CommandResult r = test::run_brash("view " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vtk/particles.pvd: no VTK series"), std::string::npos) << r.output;
}
