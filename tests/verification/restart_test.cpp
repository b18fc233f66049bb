// Checkpoints and restart (issue 6; docs/design/INTERFACE.md "Checkpoints"): a run interrupted by SIGINT writes
// DIR/checkpoint.h5 and exits 130; `brash run --restart DIR/checkpoint.h5` cuts history.h5 back to the
// checkpoint and continues, and every dataset then equals, bit for bit, that of the uninterrupted
// run: particles in their order, contact, wall and structure-contact histories, bonds with their
// reference state and breaks, the structure's state, recycled ice and its random strips, interval
// accumulators. Identity, not a tolerance: the restarted run must do exactly the same arithmetic.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <csignal>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "brash/app/output/h5.h"
#include "brash_test_support.h"

using namespace brash;

namespace {

// summary.json's throughput counts the steps this process made in its wall time (a restarted run's
// from its checkpoint's step, which it names).
void expect_throughput_of_this_process(const std::filesystem::path& dir, double first_step) {
  const double steps = test::summary_number(dir, "n_steps"), n = test::summary_number(dir, "n_particles");
  const double wall = test::summary_number(dir, "wall_time"),
               rate = test::summary_number(dir, "particle_steps_per_second");
  ASSERT_GT(wall, 0.0);
  EXPECT_NEAR(rate, n * (steps - first_step) / wall, 1e-8 * rate) << dir;
}

// Runs `scene` (with `sets`) once straight through and once interrupted after step `at` and restarted.
void check_restart(const std::string& name, const std::filesystem::path& scene, const std::string& sets,
                   int at) {
  const std::filesystem::path full = test::fresh_dir(name + "_full"), cut = test::fresh_dir(name + "_cut");
  const std::string run = "run " + scene.string() + " " + sets + " -o ";
  test::CommandResult r = test::run_brash(run + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_brash(run + cut.string() + " --interrupt-at-step " + std::to_string(at));
  ASSERT_EQ(r.exit_code, 130) << r.output;
  ASSERT_TRUE(std::filesystem::exists(cut / "checkpoint.h5"));
  r = test::run_brash("run --restart " + (cut / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("restarting from"), std::string::npos);
  test::expect_same_history(full, cut);
  EXPECT_TRUE(std::isnan(test::summary_number(full, "restarted_at_step")));
  expect_throughput_of_this_process(full, 0.0);
  EXPECT_EQ(test::summary_number(cut, "restarted_at_step"), double(at));
  expect_throughput_of_this_process(cut, double(at));
}

}  // namespace

TEST(Restart, CoupledShellBrokenIceInWaterIsBitIdentical) {
  // Bonded floes in a current on the shell pile; the cut falls inside a structure step (10 substeps)
  // and inside a history interval.
  check_restart("restart_shell", test::scenes_dir() / "broken_ice_pile.toml",
                "--set run.duration=0.3 --set structure.model=shell", 3337);
}

TEST(Restart, CoupledModalBrokenIceInWaterIsBitIdentical) {
  // The main example as it is (12 modes, no static correction, 10 DEM steps per structure step):
  // the modal coordinates and the acceleration the model computes only when asked are state.
  check_restart("restart_modal", test::scenes_dir() / "broken_ice_pile.toml", "--set run.duration=0.3", 3337);
}

TEST(Restart, BreakingLevelIceIsBitIdentical) {
  // A pushed sheet breaking on the rigid pile: bonds break before and after the cut.
  check_restart("restart_level", test::scenes_dir() / "level_ice_pile.toml", "--set run.duration=0.6", 2501);
}

TEST(Restart, RateDependentBondsAreBitIdentical) {
  // The same sheet with strain-rate-dependent strength (docs/physics-choices.md §31): each bond's
  // filtered strain rate is state, and a restart that lost it would break other bonds. Strong
  // tensile bonds, so that the sheet fails in compression, where the rate applies; a long filter
  // (0.2 s) and a transition at 1 s⁻¹ keep the bonds' factors in the ductile branch, above its
  // floor; the cut (step 7000, t = 0.22 s) falls inside the crushing, which starts at 0.18 s.
  // (Checked: with the filtered rate zeroed on loading, /bonds/broken differs in 376 of 599 rows.)
  check_restart(
      "restart_rate", test::scenes_dir() / "level_ice_pile.toml",
      "--set run.duration=0.6 --set ice.0.bonds.tensile_strength=3e6 --set ice.0.bonds.compressive_strength=0.6e6 "
      "--set ice.0.bonds.strain_rate_transition=1 --set ice.0.bonds.strain_rate_time=0.2",
      7000);
}

TEST(Restart, RateDependentCrushingIsBitIdentical) {
  // The sheet crushing on the pile under the rate law (docs/failure-laws.md "Rate-dependent
  // crushing"): each structure contact's failure state is state; closure at 0.2 m/s against a
  // transition at 0.1 m/s fails contacts brittly, and those the sheet's bouncing slows creep again.
  check_restart(
      "restart_rate_crushing", test::scenes_dir() / "level_ice_pile.toml",
      "--set run.duration=0.5 --set ice.0.bonds.tensile_strength=3e6 --set materials.ice.crushing_pressure=0.5e6 "
      "--set materials.ice.ductile_pressure=1e6 --set materials.ice.transition_speed=0.1",
      7000);
}

TEST(Restart, RecycledWindowIsBitIdentical) {
  const std::filesystem::path dir = test::fresh_dir("restart_window_scene");
  const std::filesystem::path scene = test::write_file(dir / "window.toml", R"(
[run]
duration = 3.0
dt = "auto"
[output]
history_interval = 0.01
vtk_interval = 0.5
[water]
current = [1.0, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e7
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[ice]]
kind = "broken"
material = "ice"
region = { x = [-3.0, 3.0], y = [-2.0, 2.0] }
thickness = 0.2
layers = 1
concentration = 0.6
floe_size = [0.4, 0.7]
recycle = true
)");
  check_restart("restart_window", scene, "", 5001);
}

TEST(Restart, RealSigintThenRestartIsBitIdentical) {
  // The signal itself (timeout sends SIGINT after 2 s of a run of about 7 s here); a signal that came
  // while the system was still being built stops the run at its first step, so any moment works.
  const std::filesystem::path scene = test::scenes_dir() / "level_ice_pile.toml";
  const std::filesystem::path full = test::fresh_dir("sigint_full"), cut = test::fresh_dir("sigint_cut");
  test::CommandResult r = test::run_brash("run " + scene.string() + " -o " + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const int rc =
      std::system(("timeout --preserve-status -s INT 2 " + std::string(BRASH_EXECUTABLE) + " run " +
                   scene.string() + " -o " + cut.string() + " > " + (cut / "log.txt").string() + " 2>&1")
                      .c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 130) << "the run finished within 2 s or did not stop on SIGINT";
  r = test::run_brash("run --restart " + (cut / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  test::expect_same_history(full, cut);
}

TEST(Restart, EditedSceneOrMissingCheckpointIsRefused) {
  const std::filesystem::path dir = test::fresh_dir("restart_refused");
  std::filesystem::copy_file(test::scenes_dir() / "level_ice_pile.toml", dir / "scene.toml");
  test::CommandResult r =
      test::run_brash("run " + (dir / "scene.toml").string() + " --set run.duration=0.2 -o " +
                      (dir / "out").string() + " --interrupt-at-step 100");
  ASSERT_EQ(r.exit_code, 130) << r.output;
  {
    std::ifstream in(dir / "scene.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find("friction = 0.3\n");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 15, "friction = 0.31\n");
    std::ofstream(dir / "scene.toml") << text;
  }
  r = test::run_brash("run --restart " + (dir / "out" / "checkpoint.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has changed since the checkpoint"), std::string::npos) << r.output;
  r = test::run_brash("run --restart " + (dir / "nowhere.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no such checkpoint file"), std::string::npos) << r.output;
}

// A checkpoint written by a build that did not know a key (here contact.cell_rolling, removed from
// the scene the checkpoint saved): the scene it saved, read by this build, is the scene now, so the
// run continues with the key at its default, names it, and ends as the run in one go does. A key
// the saved scene holds at another value than the scene now is still refused.
TEST(Restart, CheckpointWithoutANewerKeyContinuesAtItsDefault) {
  const std::filesystem::path scene = test::scenes_dir() / "level_ice_pile.toml";
  const std::filesystem::path full = test::fresh_dir("restart_newkey_full"),
                              cut = test::fresh_dir("restart_newkey_cut");
  const std::string run = "run " + scene.string() + " --set run.duration=0.2 -o ";
  test::CommandResult r = test::run_brash(run + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_brash(run + cut.string() + " --interrupt-at-step 400");
  ASSERT_EQ(r.exit_code, 130) << r.output;
  auto rewrite_saved_scene = [&](const std::string& from, const std::string& to) {
    h5::File f = h5::File::open(cut / "checkpoint.h5", h5::File::Mode::read_write);
    std::string text = f.string_attribute("resolved_scene");
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, from.size(), to);
    ASSERT_GE(H5Adelete(f.id(), "resolved_scene"), 0);
    f.set_attribute("resolved_scene", text);
  };
  rewrite_saved_scene("cell_rolling = true\n", "cell_rolling = false\n");
  r = test::run_brash("run --restart " + (cut / "checkpoint.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has changed since the checkpoint"), std::string::npos) << r.output;
  rewrite_saved_scene("cell_rolling = false\n", "");
  r = test::run_brash("run --restart " + (cut / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("written by a build without contact.cell_rolling = true"), std::string::npos)
      << r.output;
  test::expect_same_history(full, cut);
}

TEST(Restart, SigkilledRunRecoversWithTheDocumentedH5clear) {
  // SIGKILL gives the run no chance to close history.h5: the file stays marked open and its recorded
  // end of file is the one written when SWMR writing began. The restart must refuse it with the fix
  // (docs/scenes.md), and after `h5clear -s -i` continue to the uninterrupted run's history, bit for bit.
  if (std::system("command -v h5clear > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "h5clear (hdf5-tools) is not installed";
  const std::filesystem::path scene = test::scenes_dir() / "level_ice_pile.toml";
  const std::filesystem::path full = test::fresh_dir("sigkill_full"), cut = test::fresh_dir("sigkill_cut");
  const std::string sets = " --set output.checkpoint_interval=0.3 -o ";
  test::CommandResult r = test::run_brash("run " + scene.string() + sets + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Kill the run 1 s after its first checkpoint appeared (written to a temporary file, then renamed).
  const std::string checkpoint = (cut / "checkpoint.h5").string();
  const std::string script =
      std::string(BRASH_EXECUTABLE) + " run " + scene.string() + sets + cut.string() + " > " +
      (cut / "log.txt").string() + " 2>&1 & pid=$!; for i in $(seq 600); do [ -f " + checkpoint +
      " ] && break; sleep 0.05; done; sleep 1; kill -KILL $pid 2> /dev/null; wait $pid; echo $? > " +
      (cut / "rc.txt").string();
  ASSERT_EQ(std::system(("bash -c '" + script + "'").c_str()), 0);
  std::ifstream rc_file(cut / "rc.txt");
  int rc = 0;
  rc_file >> rc;
  ASSERT_EQ(rc, 128 + SIGKILL) << "the run finished before it was killed";
  r = test::run_brash("run --restart " + checkpoint);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("h5clear -s -i " + (cut / "history.h5").string()), std::string::npos) << r.output;
  ASSERT_EQ(std::system(("h5clear -s -i " + (cut / "history.h5").string()).c_str()), 0);
  r = test::run_brash("run --restart " + checkpoint);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  test::expect_same_history(full, cut);
}

namespace {

// Multiplies the checkpoint's dt (/state/clock/dt) by `factor`: a checkpoint as another build,
// whose time-step estimate converged elsewhere, would have written it.
void scale_checkpoint_dt(const std::filesystem::path& file, double factor) {
  h5::File f = h5::File::open(file, h5::File::Mode::read_write);
  h5::Dataset d = f.dataset("/state/clock/dt");
  std::vector<double> dt = d.read_doubles();
  ASSERT_EQ(dt.size(), 1u);
  dt[0] *= factor;
  d.write(dt.data());
}

}  // namespace

TEST(Restart, CheckpointOfAnotherBuildContinuesWithItsStep) {
  // A build whose dt estimate differs (within kRestartDtTolerance = 1 %) continues a checkpoint with
  // the checkpoint's dt and the step counts that dt gives, and says so; a dt 2 % away is refused.
  const std::filesystem::path scene = test::scenes_dir() / "level_ice_pile.toml";
  const std::string sets = " --set run.duration=0.3 --set output.history_interval=2e-3 -o ";
  const std::filesystem::path full = test::fresh_dir("other_build_full"),
                              near = test::fresh_dir("other_build_near"),
                              far = test::fresh_dir("other_build_far");
  test::CommandResult r = test::run_brash("run " + scene.string() + sets + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double dt_own = test::summary_number(full, "dt");
  for (const auto& dir : {near, far}) {
    r = test::run_brash("run " + scene.string() + sets + dir.string() + " --interrupt-at-step 1000");
    ASSERT_EQ(r.exit_code, 130) << r.output;
  }
  const double factor = 1.0 + 5e-4;  // what two builds' estimates of the 3-layer study scene differed by
  scale_checkpoint_dt(near / "checkpoint.h5", factor);
  scale_checkpoint_dt(far / "checkpoint.h5", 1.02);
  r = test::run_brash("run --restart " + (far / "checkpoint.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("more than 1 %"), std::string::npos) << r.output;

  r = test::run_brash("run --restart " + (near / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("a checkpoint of another build"), std::string::npos) << r.output;
  const double dt = dt_own * factor;
  EXPECT_NEAR(test::summary_number(near, "dt"), dt, 1e-9 * dt);  // summary.json has 10 digits
  EXPECT_EQ(test::summary_number(near, "n_steps"), double(std::llround(0.3 / dt)));
  // After the checkpoint, samples every llround(2e-3 / dt) steps of the checkpoint's dt, as the
  // build that wrote it sampled before (here, the samples before it have this build's dt).
  const test::Dataset t = test::read_dataset(near / "history.h5", "/time");
  ASSERT_GT(t.values.size(), 100u);
  const double spacing = double(std::llround(2e-3 / dt)) * dt;
  int after = 0;
  for (std::size_t k = 1; k < t.values.size(); ++k) {
    if (t.values[k - 1] < 1000.5 * dt) continue;
    ASSERT_NEAR(t.values[k] - t.values[k - 1], spacing, 1e-9 * spacing) << k;
    ++after;
  }
  EXPECT_GT(after, 50);
  // The run itself goes on as the uninterrupted one would, to the change of step: the ice load
  // over the last 0.1 s agrees within 5 % on the mean (the same scene, a step 0.05 % longer).
  const test::Dataset fa = test::read_dataset(full / "history.h5", "/ice_load/force"),
                      fb = test::read_dataset(near / "history.h5", "/ice_load/force");
  auto mean_fx = [](const test::Dataset& d, const test::Dataset& time) {
    double s = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < time.values.size(); ++k)
      if (time.values[k] > 0.2) s += d.values[3 * k], ++n;
    return s / n;
  };
  const double a = mean_fx(fa, test::read_dataset(full / "history.h5", "/time")), b = mean_fx(fb, t);
  EXPECT_GT(std::abs(a), 0.0);
  EXPECT_NEAR(b, a, 0.05 * std::abs(a));
}

TEST(Restart, CheckpointOfAnotherBuildAtTheCouplingLimit) {
  // A thin shell whose coupling limit caps the automatic step: another build's step, 5e-4 above
  // this build's, lies above this build's estimate of the limit. It is continued (the limit is an
  // estimate to the same tolerance), with one DEM step per structure step as before.
  const std::filesystem::path scene = test::scenes_dir() / "study_broken_ice.toml";
  const std::filesystem::path dir = test::fresh_dir("other_build_limit");
  const std::string sets =
      " --set 'structure.model=\"shell\"' --set structure.thickness=0.002 --set run.duration=0.003 -o ";
  test::CommandResult r =
      test::run_brash("run " + scene.string() + sets + dir.string() + " --interrupt-at-step 50");
  ASSERT_EQ(r.exit_code, 130) << r.output;
  ASSERT_NE(r.output.find("1 DEM steps per structure step (coupling limit"), std::string::npos)
      << "the scene no longer caps dt at the coupling limit: " << r.output;
  scale_checkpoint_dt(dir / "checkpoint.h5", 1.0 + 5e-4);
  r = test::run_brash("run --restart " + (dir / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("a checkpoint of another build"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 DEM steps per structure step"), std::string::npos) << r.output;
  EXPECT_EQ(test::first_non_finite(dir / "history.h5"), "") << "NaN or Inf in the history";
}

TEST(Restart, CopiedRunDirectoryContinuesInTheCopy) {
  // A run directory copied to branch a run (or moved): the restart continues beside the checkpoint
  // it is given, and the directory the run started in is not touched (it may be another run's).
  const std::filesystem::path scene = test::scenes_dir() / "level_ice_pile.toml";
  const std::string sets = " --set run.duration=0.3";
  const std::filesystem::path full = test::fresh_dir("copied_full"), cut = test::fresh_dir("copied_cut"),
                              copy = test::fresh_dir("copied_copy");
  test::CommandResult r = test::run_brash("run " + scene.string() + sets + " -o " + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_brash("run " + scene.string() + sets + " -o " + cut.string() + " --interrupt-at-step 1201");
  ASSERT_EQ(r.exit_code, 130) << r.output;
  std::filesystem::remove_all(copy);
  std::filesystem::copy(cut, copy, std::filesystem::copy_options::recursive);
  const auto size_before = std::filesystem::file_size(cut / "history.h5");
  const auto time_before = std::filesystem::last_write_time(cut / "history.h5");
  r = test::run_brash("run --restart " + (copy / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("continuing in " + copy.string()), std::string::npos) << r.output;
  test::expect_same_history(full, copy);
  EXPECT_EQ(std::filesystem::file_size(cut / "history.h5"), size_before);
  EXPECT_EQ(std::filesystem::last_write_time(cut / "history.h5"), time_before);
  EXPECT_FALSE(std::filesystem::exists(cut / "summary.json"));  // the interrupted original did not finish
}
