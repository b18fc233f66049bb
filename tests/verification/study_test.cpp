// `brash study` (issue 6; docs/design/INTERFACE.md): a 2 × 2 grid with 2 seeds writes study.csv with one row per
// setting (the varied keys, seeds, statistics with their 95 % intervals, timing columns) and
// runs.csv with one row per run; each row's mean and interval agree with the runs it summarizes,
// computed here independently (mean, s/√n × t(0.975, 1) = 12.706).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "brash_test_support.h"

using namespace brash;

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(split_csv(line));
  return rows;
}

int column(const std::vector<std::string>& head, const std::string& name) {
  for (std::size_t k = 0; k < head.size(); ++k)
    if (head[k] == name) return int(k);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// Broken ice drifting onto a rigid pile, 0.4 s.
const char* const kScene = R"(
[run]
duration = 0.4
[output]
history_interval = 1e-3
spin_up = 0.05
[water]
current = [0.5, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 0.5
friction = 0.15
[[ice]]
kind = "broken"
material = "ice"
region = { x = [-1.6, -0.3], y = [-0.6, 0.6] }
thickness = 0.1
layers = 1
concentration = 0.5
floe_size = [0.2, 0.5]
[structure]
model = "rigid"
cylinder = { diameter = 0.55, height = 1.0, base_z = -0.5, elements = 300 }
material = "steel"
thickness = 0.01
clamp = ["base"]
)";

}  // namespace

TEST(Study, GridOfTwoByTwoWithTwoSeeds) {
  const std::filesystem::path dir = test::fresh_dir("study_grid");
  const std::filesystem::path scene = test::write_file(dir / "scene.toml", kScene);
  const test::CommandResult r = test::run_brash(
      "study " + scene.string() +
      " --vary materials.ice.friction=0.1,0.4 --vary 'water.current=[0.4, 0.0, 0.0],[0.6, 0.0, 0.0]'"
      " --seeds 2 -o " +
      (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto study = read_csv(dir / "out" / "study.csv");
  const auto runs = read_csv(dir / "out" / "runs.csv");
  ASSERT_EQ(study.size(), 5u) << "header + one row per setting";
  ASSERT_EQ(runs.size(), 9u) << "header + one row per run";
  const auto& head = study[0];
  EXPECT_EQ(head[0], "materials.ice.friction");
  EXPECT_EQ(head[1], "water.current");
  for (const char* c : {"seeds", "Fx_mean", "Fx_mean_ci95", "Fx_significant_ci95", "Fx_max", "wall_time",
                        "wall_time_ci95", "steps", "particles", "particle_steps_per_second"})
    column(head, c);
  const int c_mean = column(head, "Fx_mean"), c_ci = column(head, "Fx_mean_ci95");
  const int r_mean = column(runs[0], "Fx_mean"), r_set = column(runs[0], "setting");
  for (std::size_t g = 1; g < study.size(); ++g) {
    EXPECT_EQ(study[g][column(head, "seeds")], "2");
    EXPECT_EQ(study[g][column(head, "failed")], "0");
    std::vector<double> x;
    for (std::size_t k = 1; k < runs.size(); ++k)
      if (std::stoi(runs[k][r_set]) == int(g - 1)) x.push_back(std::stod(runs[k][r_mean]));
    ASSERT_EQ(x.size(), 2u);
    const double mean = 0.5 * (x[0] + x[1]);
    const double hw = 12.706 * std::abs(x[0] - x[1]) / std::sqrt(2.0) / std::sqrt(2.0);
    EXPECT_NEAR(std::stod(study[g][c_mean]), mean, 1e-5 * std::abs(mean) + 1e-9);
    // runs.csv and study.csv carry 6 significant digits: each run's value is off by up to 5e-6 of
    // itself, which the half-width of two runs carries with t/2 = 6.353 (and its own rounding).
    const double rounding = 6.353 * 5e-6 * (std::abs(x[0]) + std::abs(x[1])) + 5e-6 * hw + 1e-9;
    EXPECT_NEAR(std::stod(study[g][c_ci]), hw, rounding);
    EXPECT_GT(std::stod(study[g][column(head, "particle_steps_per_second")]), 0.0);
    EXPECT_GT(mean, 0.0) << "the ice drifts in +x onto the pile";
  }
  // Each run's summary has the ice force coefficient C = F/(ρ_i·v²·D·h) (docs/design/PHYSICS.md §4) on the scale
  // 910 kg/m³ × (0.4 m/s)² × 0.55 m × 0.1 m for the first setting.
  {
    std::ifstream in(dir / "out" / "runs" / "000_seed1" / "summary.json");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find("\"force_coefficient_x\"");
    ASSERT_NE(at, std::string::npos) << text;
    auto number_after = [&](const std::string& key) {
      const std::size_t k = text.find("\"" + key + "\": ", at);
      return std::stod(text.substr(k + key.size() + 4));
    };
    EXPECT_NEAR(number_after("scale"), 910.0 * 0.16 * 0.55 * 0.1, 1e-9);
    EXPECT_NEAR(number_after("mean") * number_after("scale"), std::stod(runs[1][r_mean]),
                1e-5 * std::abs(std::stod(runs[1][r_mean])));
  }
  // The two seeds of a setting are different fields: different loads.
  EXPECT_NE(runs[1][r_mean], runs[2][r_mean]);
}

TEST(Study, BadVaryIsAnInputError) {
  const test::CommandResult r =
      test::run_brash("study " + (test::scenes_dir() / "example.toml").string() + " --vary run.nonsense=1,2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nonsense"), std::string::npos) << r.output;
}

TEST(Study, ResumeKeepsFinishedRunsAndContinuesACheckpointedOne) {
  // A study stopped during its second run (its checkpoint written, its row not) and resumed: the
  // first run comes from runs.csv, the second continues from its checkpoint, and study.csv equals
  // that of the study run in one go (the restart is bit for bit; one seed per setting, so each
  // statistic is the run's own). The continued run's wall time is that of both its parts.
  const std::filesystem::path dir = test::fresh_dir("study_resume");
  const std::filesystem::path scene = test::write_file(dir / "scene.toml", kScene);
  const std::string study = "study " + scene.string() + " --vary materials.ice.friction=0.1,0.4 -o ";
  test::CommandResult r = test::run_brash(study + (dir / "whole").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_brash(study + (dir / "parts").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Undo the second run's end: drop its row and stop it again, as the study ran it, after 150 steps.
  {
    const auto rows = read_csv(dir / "parts" / "runs.csv");
    ASSERT_EQ(rows.size(), 3u);
    std::ifstream in(dir / "parts" / "runs.csv");
    std::string head, first;
    std::getline(in, head);
    std::getline(in, first);
    in.close();
    std::ofstream(dir / "parts" / "runs.csv") << head << "\n" << first << "\n";
  }
  const std::filesystem::path second = dir / "parts" / "runs" / "001_seed1";
  r = test::run_brash("run " + scene.string() +
                      " --set materials.ice.friction=0.4 --set run.seed=1 --set "
                      "output.vtk_interval=0.0 -o " +
                      second.string() + " --interrupt-at-step 150");
  ASSERT_EQ(r.exit_code, 130) << r.output;
  r = test::run_brash(study + (dir / "parts").string() + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("run 1 kept from"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run 2 continues from"), std::string::npos) << r.output;
  const auto whole = read_csv(dir / "whole" / "study.csv"), parts = read_csv(dir / "parts" / "study.csv");
  ASSERT_EQ(whole.size(), 3u);
  ASSERT_EQ(parts.size(), whole.size());
  for (const char* c :
       {"Fx_mean", "Fx_significant", "Fx_max", "Fy_mean", "steps", "particles", "bonds_broken"})
    for (std::size_t g = 1; g < whole.size(); ++g)
      EXPECT_EQ(parts[g][column(parts[0], c)], whole[g][column(whole[0], c)]) << c << ", setting " << g - 1;
  // The continued run's row: both parts' wall time, which its summary gives as wall_time_total.
  const auto runs = read_csv(dir / "parts" / "runs.csv");
  ASSERT_EQ(runs.size(), 3u);
  std::ifstream in(second / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto number = [&](const std::string& key) {
    const std::size_t k = text.find("\"" + key + "\": ");
    return k == std::string::npos ? std::nan("") : std::stod(text.substr(k + key.size() + 4));
  };
  const double part = number("wall_time"), total = number("wall_time_total");
  ASSERT_GT(total, part) << text;
  EXPECT_NEAR(std::stod(runs[2][column(runs[0], "wall_time")]), total, 1e-5 * total);

  // Resuming with other --vary values is refused before anything runs.
  r = test::run_brash("study " + scene.string() + " --vary materials.ice.friction=0.1,0.5 -o " +
                      (dir / "parts").string() + " --resume");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("resume with the same --vary values"), std::string::npos) << r.output;
  // So is a runs.csv whose columns are not those of this scene's runs.
  {
    std::ifstream csv_in(dir / "parts" / "runs.csv");
    std::string csv((std::istreambuf_iterator<char>(csv_in)), std::istreambuf_iterator<char>());
    csv_in.close();
    const std::size_t at = csv.find("Fx_mean");
    ASSERT_NE(at, std::string::npos);
    csv.replace(at, 7, "Fx_average");
    std::ofstream(dir / "parts" / "runs.csv") << csv;
  }
  r = test::run_brash(study + (dir / "parts").string() + " --resume");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("its columns are not those of this scene's runs"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("study: run 1 kept"), std::string::npos)
      << "refused before anything ran: " << r.output;
}

// `mpirun -np N brash study` (issue 32, "Studies over ranks"; docs/commands.md): the runs go
// round-robin to the ranks, one rank each, and rank 0 gathers their rows. On 3 ranks (4 runs: an
// uneven share) study.csv and runs.csv equal the serial study's in every column but the wall-clock
// ones (each run is deterministic, whatever process runs it); no rank file is left. Resumed on 2
// ranks after its last two rows are dropped, it keeps the first two and runs the others again, to
// the same runs.csv and the same table within the rounding of the kept rows. Another command on several ranks is refused (exit 2), naming the command.
TEST(Study, OverRanksGivesTheSerialStudy) {
#ifndef BRASH_MPIEXEC
  GTEST_SKIP() << "built without MPI (libopenmpi-dev)";
#else
  const std::filesystem::path dir = test::fresh_dir("study_ranks");
  const std::filesystem::path scene = test::write_file(dir / "scene.toml", kScene);
  const std::string args =
      " study " + scene.string() + " --vary materials.ice.friction=0.1,0.4 --seeds 2 -o ";
  const std::string mpirun = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                             BRASH_MPIEXEC + " --oversubscribe -np ";
  test::CommandResult r = test::run_brash(args + (dir / "serial").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(mpirun + "3 " + BRASH_EXECUTABLE + args + (dir / "ranks").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // `rounding`: the relative tolerance of a statistic over runs read back from runs.csv (6 digits).
  auto same = [&](const std::string& name, double rounding = 0.0) {
    const auto a = read_csv(dir / "serial" / name), b = read_csv(dir / "ranks" / name);
    ASSERT_EQ(a.size(), b.size()) << name;
    ASSERT_EQ(a[0], b[0]) << name << ": the header";
    for (std::size_t row = 1; row < a.size(); ++row)
      for (std::size_t c = 0; c < a[0].size(); ++c) {
        const std::string& col = a[0][c];
        if (col.rfind("wall_time", 0) == 0 || col.rfind("particle_steps_per_second", 0) == 0) continue;
        if (rounding == 0.0 || a[row][c] == b[row][c] || a[row][c] == "nan") {
          EXPECT_EQ(a[row][c], b[row][c]) << name << ", row " << row << ", " << col;
        } else {
          const double x = std::stod(a[row][c]), y = std::stod(b[row][c]);
          EXPECT_NEAR(y, x, rounding * std::abs(x) + 1e-9) << name << ", row " << row << ", " << col;
        }
      }
  };
  same("study.csv");
  same("runs.csv");
  for (const auto& e : std::filesystem::directory_iterator(dir / "ranks"))
    EXPECT_EQ(e.path().filename().string().rfind("runs.rank", 0), std::string::npos) << e.path();
  // Resume on 2 ranks with the last two rows gone.
  {
    std::ifstream in(dir / "ranks" / "runs.csv");
    std::string head, first, second;
    std::getline(in, head);
    std::getline(in, first);
    std::getline(in, second);
    in.close();
    std::ofstream(dir / "ranks" / "runs.csv") << head << "\n" << first << "\n" << second << "\n";
  }
  std::filesystem::remove_all(dir / "ranks" / "runs" / "001_seed1");
  std::filesystem::remove_all(dir / "ranks" / "runs" / "001_seed2");
  r = test::run_command(mpirun + "2 " + BRASH_EXECUTABLE + args + (dir / "ranks").string() + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("run 1 kept from"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run 2 kept from"), std::string::npos) << r.output;
  // The kept runs' statistics are those of their 6-digit rows, as in a serial resumed study: the
  // interval of two values differing by 5e-6 relative moves by up to 1e-5/|difference| of itself.
  same("study.csv", 2e-3);
  same("runs.csv");
  r = test::run_command(mpirun + "2 " + BRASH_EXECUTABLE + " check " + scene.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("only `brash study`"), std::string::npos) << r.output;
#endif
}
