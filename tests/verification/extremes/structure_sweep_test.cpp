// Stability at the extremes, structure (issue 7): a sphere hitting the 0.55 m shell pile at 1 m/s
// - for shell thickness/diameter from 1/1000 to 1/5: the run either finishes with every value finite
//   and the sphere bounced back (not through the wall), or is refused before it starts with exit 2
//   and the coupling limit named (a 0.55 mm wall has too little nodal mass for one DEM step);
//   `check` warns where thin-shell theory stops holding (t/D > 1/10);
// - for particle radii from 0.1× to 10× the triangle size (about 0.1 m here), on the modal model (a
//   1 m sphere of ice on the 10 mm wall needs DEM steps of 3 µs, docs/physics-choices.md §30; the
//   contact geometry is the shell's): finished, finite, and the sphere's momentum change equal to
//   the impulse of the recorded ice load within 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "brash_test_support.h"

using namespace brash;

namespace {

std::string scene(double thickness, double radius, const std::string& model = "shell") {
  std::ostringstream s;
  s.precision(17);
  s << "[run]\nduration = " << (model == "shell" ? 0.25 : 0.12) << "\ngravity = 0.0\nimpact_speed = 2.0\n"
    << "[output]\nhistory_interval = 1e-3\nmonitor_particles = [0]\n"
    << "[materials.ice]\ndensity = 910.0\nyoungs_modulus = 1e8\npoisson_ratio = 0.33\nrestitution = 0.5\nfriction = 0.2\n"
    << "[materials.steel]\ndensity = 7850.0\nyoungs_modulus = 2.1e11\npoisson_ratio = 0.3\nrestitution = 0.5\nfriction = 0.2\n"
    << "[structure]\nmodel = \"" << model
    << "\"\ncylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 600 }\n"
    << "material = \"steel\"\nthickness = " << thickness
    << "\nclamp = [\"base\"]\ndamping_ratio = 0.05\nsubsteps = 5\n"
    << "[[ice]]\nkind = \"spheres\"\nmaterial = \"ice\"\n[[ice.spheres]]\nposition = ["
    << -(0.275 + radius + 0.01) << ", 0.0, 0.0]\nradius = " << radius << "\nvelocity = [1.0, 0.0, 0.0]\n";
  return s.str();
}

struct Outcome {
  int code;
  std::string text;
  std::filesystem::path h5;
};

Outcome run(const std::string& name, double thickness, double radius, const std::string& model = "shell") {
  const std::filesystem::path dir = test::fresh_dir(name);
  const std::filesystem::path file = test::write_file(dir / "s.toml", scene(thickness, radius, model));
  const test::CommandResult r = test::run_brash("run " + file.string() + " -o " + (dir / "out").string());
  return {r.exit_code, r.output, dir / "out" / "history.h5"};
}

void expect_finite(const std::filesystem::path& h5, const std::string& tag) {
  EXPECT_EQ(test::first_non_finite(h5), "") << tag;
}

}  // namespace

TEST(ExtremesStructure, ShellThicknessFromOneThousandthToOneFifthOfTheDiameter) {
  int finished = 0;
  for (double ratio : {1.0 / 1000, 1.0 / 100, 1.0 / 20, 1.0 / 5}) {
    const double t = 0.55 * ratio;
    std::ostringstream tag;
    tag << "t/D = " << ratio;
    const std::filesystem::path dir =
        test::fresh_dir("extremes_shell_check_" + std::to_string(int(1 / ratio)));
    const test::CommandResult chk =
        test::run_brash("check " + test::write_file(dir / "s.toml", scene(t, 0.05)).string());
    EXPECT_EQ(chk.output.find("thin-shell") != std::string::npos, ratio > 0.1) << tag.str() << "\n"
                                                                               << chk.output;
    const Outcome r = run("extremes_shell_" + std::to_string(int(1 / ratio)), t, 0.05);
    if (r.code == 2) {
      EXPECT_NE(r.text.find("coupling limit"), std::string::npos) << tag.str() << "\n" << r.text;
      continue;
    }
    ASSERT_EQ(r.code, 0) << tag.str() << "\n" << r.text;
    ++finished;
    expect_finite(r.h5, tag.str());
    const test::Dataset v = test::read_dataset(r.h5, "/particles/velocity");
    EXPECT_LT(v.values[v.values.size() - 3], 0.0) << tag.str() << ": the sphere bounces back off the wall";
  }
  EXPECT_GE(finished, 3) << "only the thinnest wall may be refused";
}

TEST(ExtremesStructure, ParticleRadiusFromATenthToTenTimesTheTriangleSize) {
  for (double radius : {0.01, 0.1, 1.0}) {
    std::ostringstream tag;
    tag << "R = " << radius << " m";
    const Outcome r = run("extremes_radius_" + std::to_string(int(radius * 100)), 0.01, radius, "modal");
    ASSERT_EQ(r.code, 0) << tag.str() << "\n" << r.text;
    expect_finite(r.h5, tag.str());
    const test::Dataset f = test::read_dataset(r.h5, "/ice_load/force");
    const test::Dataset t = test::read_dataset(r.h5, "/time");
    const test::Dataset v = test::read_dataset(r.h5, "/particles/velocity");
    double impulse = 0.0;
    for (std::size_t k = 0; k < t.values.size(); ++k)
      impulse += f.values[3 * k] * (t.values[k] - (k ? t.values[k - 1] : 0.0));
    const double m = 910.0 * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double dp = m * (v.values[v.values.size() - 3] - 1.0);
    EXPECT_GT(impulse, 0.0) << tag.str();
    EXPECT_NEAR(impulse, -dp, 1e-6 * std::abs(dp)) << tag.str();
  }
}
