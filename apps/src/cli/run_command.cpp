// `brash run`: read the scene (or a checkpoint), build the system, step it, write history.h5, the VTK
// series, checkpoints and summary.json.
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/cli/commands.h"
#include "brash/app/cli/progress.h"
#include "brash/app/errors.h"
#include "brash/app/output/checkpoint.h"
#include "brash/app/output/run_output.h"
#include "brash/app/setup/simulation.h"

namespace brash::app {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

void apply_threads(int cli, int scene) {
  const int n = cli >= 0 ? cli : scene;
  if (n > 0) omp_set_num_threads(n);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// `steps`: the run's step count; `first_step`: the step it started from in this process (the
// checkpoint's on a restart, else 0); `wall`: this process's wall time, so the throughput counts
// the steps made in it.
void write_summary(const std::filesystem::path& file, const Scene& scene, const Simulation& sim,
                   std::int64_t steps, std::int64_t first_step, double wall, double wall_total,
                   const std::vector<std::string>& statistics, const CalibrationResult* calib) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the summary");
  out.precision(10);
  const double n = double(sim.system->particles().size());
  out << "{\n"
      << "  \"version\": \"" << kVersion << "\",\n"
      << "  \"scene\": \"" << scene.file.filename().string() << "\",\n"
      << "  \"n_particles\": " << sim.system->particles().size() << ",\n"
      << "  \"n_walls\": " << scene.walls.size() << ",\n"
      << "  \"n_bonds\": " << sim.system->bonds().size() << ",\n"
      << "  \"n_bonds_broken\": " << sim.system->n_bonds_broken() << ",\n"
      << "  \"dt\": " << sim.dt << ",\n"
      << "  \"dt_crit\": " << sim.estimate.dt_crit << ",\n"
      << "  \"contact_time\": " << sim.estimate.contact_time << ",\n"
      << "  \"n_steps\": " << steps << ",\n"
      << "  \"simulated_time\": " << sim.system->time() << ",\n"
      << "  \"n_neighbor_rebuilds\": " << sim.system->n_rebuilds() << ",\n"
      << "  \"wall_time\": " << wall << ",\n";
  if (first_step > 0) {
    out << "  \"restarted_at_step\": " << first_step << ",\n";
    out << "  \"wall_time_total\": ";  // all parts of the run; null where an old checkpoint did not record it
    if (std::isfinite(wall_total))
      out << wall_total;
    else
      out << "null";
    out << ",\n";
  }
  out << "  \"threads\": " << omp_get_max_threads() << ",\n"
      << "  \"particle_steps_per_second\": " << (wall > 0.0 ? n * double(steps - first_step) / wall : 0.0);
  if (sim.structure) {
    // Where the stepping time went (wall clock, this process: a restarted run counts from the restart).
    const coupling::CoupledStepper::Timing t = sim.structure->stepper->timing();
    out << ",\n  \"step_time\": {\"total\": " << t.step << ", \"dem\": " << t.dem()
        << ", \"contacts\": " << t.contacts << ", \"structure\": " << t.structure
        << ", \"structure_and_coupling_fraction\": " << t.coupling_fraction() << "}";
  }
  if (!statistics.empty()) {
    out << ",\n  \"ice_load_statistics\": {\n    \"from\": " << scene.output.spin_up
        << ",\n    \"history_interval\": " << sim.history_every * sim.dt << ",\n";
    for (std::size_t k = 0; k < statistics.size(); ++k)
      out << "    " << statistics[k] << (k + 1 < statistics.size() ? ",\n" : "\n");
    out << "  }";
  }
  if (calib) {
    const bool bending = calib->test == "bending";
    out << ",\n  \"calibration\": {\"test\": \"" << calib->test << "\", \"span\": " << calib->span
        << ", \"width\": " << calib->width << ", \"depth\": " << calib->depth
        << ", \"height\": " << calib->height << ", \"gauge\": " << calib->gauge
        << ", \"youngs_modulus\": " << calib->youngs_modulus << ", \""
        << (bending ? "flexural_strength" : "compressive_strength") << "\": " << calib->strength
        << ", \"peak_force\": " << calib->peak_force << ", \"strain_at_peak\": " << calib->strain_at_peak
        << ", \"failed\": " << (calib->failed ? "true" : "false")
        << ", \"bonds_broken\": " << calib->bonds_broken << "}";
  }
  out << "\n}\n";
}

}  // namespace

int run_command(const CommonOptions& given, RunReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  // Signals from the start: one that arrives while the system is built stops the run at its first step.
  g_signal.store(0);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // 1. Scene: from the command line, or as the checkpoint recorded it.
  CommonOptions options = given;
  std::optional<MemoryArchive> restart;
  RunIdentity saved;
  if (options.restart) {
    restart = read_checkpoint(*options.restart, saved);
    if (!options.scene.empty() || !options.overrides.empty() || options.output_dir) {
      throw InputError("run --restart " + options.restart->string() +
                       ": takes no scene, --set or -o (the checkpoint "
                       "records them: " +
                       saved.scene.string() + ")");
    }
    options.scene = saved.scene;
    options.overrides = saved.overrides;
    // The run continues where its checkpoint lies: the history and frames beside it are the ones it
    // matches. A run directory copied (to branch a run) or moved continues there, not in the
    // directory the run started in (which may be another process's).
    const std::filesystem::path here =
        options.restart->parent_path().empty() ? "." : options.restart->parent_path();
    std::error_code ec;
    if (!std::filesystem::equivalent(here, saved.output_dir, ec)) {
      std::cerr << "brash: note: continuing in " << here.string()
                << ", the checkpoint's directory (the run started in " << saved.output_dir.string() << ")\n";
    }
    options.output_dir = here;
    options.force_dt = options.force_dt || saved.force_dt;
  }
  if (options.scene.empty()) throw InputError("run: expected a scene file (or --restart DIR/checkpoint.h5)");
  Scene scene = read_scene(options.scene, options.overrides);
  if (options.output_dir) scene.output.dir = *options.output_dir;
  if (restart && scene.resolved_toml != saved.resolved_scene) {
    throw InputError(
        options.restart->string() + ": the scene " + saved.scene.string() +
        " (with its --set overrides) has changed since the checkpoint was written; restore it to continue");
  }
  for (const std::string& k : scene.unused_keys) std::cerr << "brash: warning: unused key " << k << "\n";
  apply_threads(options.threads, scene.run.threads);

  // 2. System and time step.
  std::optional<double> checkpoint_dt;
  if (restart) {
    double dt = 0.0;
    try {
      restart->value("clock/dt", dt);
    } catch (const std::exception& e) {
      throw InputError(options.restart->string() + ": " + e.what());
    }
    checkpoint_dt = dt;
  }
  Simulation sim = prepare_simulation(scene, options.force_dt, checkpoint_dt);
  dem::DemSystem& sys = *sim.system;
  std::cerr << "brash: " << sys.particles().size() << " particles, " << sys.bonds().size()
            << " bonds, dt = " << sim.dt << " s (dt_crit = " << sim.estimate.dt_crit
            << " s, t_c = " << sim.estimate.contact_time << " s), " << sim.n_steps << " steps\n";
  CoupledStructure* cs = sim.structure.get();
  if (cs) {
    std::cerr << "brash: structure " << scene.structure.model << ", "
              << cs->built.model->mesh().triangles.size() << " triangles, " << cs->substeps
              << " DEM steps per structure step (coupling limit " << cs->coupling_limit << " s)\n";
  }
  if (restart) {
    try {
      sim.archive_state(*restart);
    } catch (const std::exception& e) {
      throw InputError(options.restart->string() + ": " + e.what());
    }
    // prepare_simulation adopted the checkpoint's dt if it lay within the tolerance of this build's.
    std::ostringstream os;
    os.precision(17);
    os << "the checkpoint's dt = " << sys.dt() << " s differs from this build's " << sim.dt_own << " s";
    if (sys.dt() != sim.dt) {
      os.precision(6);
      os << " by " << 100.0 * std::abs(sys.dt() - sim.dt_own) / sim.dt_own << " % (more than "
         << 100.0 * kRestartDtTolerance << " %); it belongs to another scene or time-step rule";
      throw InputError(options.restart->string() + ": " + os.str());
    }
    if (sim.dt != sim.dt_own) {
      std::cerr
          << "brash: warning: " << os.str() << " (a checkpoint of another build); continuing with the "
          << "checkpoint's, and its step counts. The run will not repeat an uninterrupted run of either build "
             "bit for bit\n";
    }
    std::cerr << "brash: restarting from " << options.restart->string() << " at t = " << sys.time()
              << " s, step " << sys.step_count() << "\n";
  }
  const std::int64_t first_step = sys.step_count();  // 0, or the checkpoint's step
  // Wall time of the earlier parts of a restarted run (NaN: a checkpoint that did not record it).
  const double wall_before = restart ? saved.wall_time : 0.0;

  // 3. Output.
  std::error_code ec;
  std::filesystem::create_directories(scene.output.dir, ec);
  if (ec || !std::filesystem::is_directory(scene.output.dir)) {
    throw InputError(scene.output.dir.string() + ": output.dir: cannot create the output directory (" +
                     ec.message() + ")");
  }
  RunOutput out(scene, sim, restart ? &*restart : nullptr);
  if (!restart && out.frame_due(0)) out.write_frame();
  restart.reset();

  // Checkpoints: `last_good` is a snapshot of the last sound state (refreshed every few seconds of wall
  // time at a history sample); it is what an instability writes. Periodic checkpoints and signals
  // write the current state.
  const std::filesystem::path checkpoint_file = scene.output.dir / "checkpoint.h5";
  RunIdentity id{std::filesystem::absolute(options.scene), options.overrides,
                 std::filesystem::absolute(scene.output.dir), scene.resolved_toml, options.force_dt};
  MemoryArchive last_good;
  RunIdentity last_good_id = id;
  auto snapshot = [&](MemoryArchive& a, RunIdentity& at) {
    a.clear();
    a.set_loading(false);
    sim.archive_state(a);
    out.archive_state(a);
    at = id;
    at.time = sys.time();
    at.step = sys.step_count();
    at.wall_time = wall_before + seconds_since(t0);
  };
  snapshot(last_good, last_good_id);
  auto last_snapshot = std::chrono::steady_clock::now(), last_checkpoint = last_snapshot;
  auto checkpoint_now = [&]() {
    MemoryArchive now;
    RunIdentity at;
    snapshot(now, at);
    out.flush();
    write_checkpoint(checkpoint_file, at, now);
    last_good = std::move(now);
    last_good_id = at;
    last_checkpoint = last_snapshot = std::chrono::steady_clock::now();
  };
  auto fail = [&](const std::string& what) {
    out.flush();
    std::ostringstream os;
    os << "unstable at t = " << sys.time() << " s, step " << sys.step_count() << ": " << what;
    try {
      write_checkpoint(checkpoint_file, last_good_id, last_good);
      os << "; the last good state (t = " << last_good_id.time << " s) is in " << checkpoint_file.string();
    } catch (const InputError& e) {
      os << "; no checkpoint written (" << e.what() << ")";
    }
    throw InstabilityError(os.str());
  };

  // 4. Step.
  Progress progress(sim.n_steps * sim.dt, sim.n_steps, first_step);
  std::int64_t rebuilds = sys.n_rebuilds();
  const double v_imp0 = sim.impact_speed;
  for (std::int64_t s = sys.step_count() + 1; s <= sim.n_steps; ++s) {
    sim.step();
    if (cs && cs->contacts->behind_skin() >= 0) {
      std::ostringstream os;
      os << "particle " << cs->contacts->behind_skin()
         << " is behind the structure's skin (it went through the "
         << "structure); lower run.dt or structure.substeps";
      fail(os.str());
    }
    if (sys.n_rebuilds() != rebuilds) {
      // Re-estimate the critical step on the new neighbour list (warm-started power iteration).
      rebuilds = sys.n_rebuilds();
      const double v_imp =
          sim.impact_speed_auto ? std::max(v_imp0, default_impact_speed(sys.max_speed())) : v_imp0;
      const dem::TimeStepEstimate est = sys.estimate_time_step(v_imp, 10);
      if (sim.dt > 1.1 * est.dt_crit && !sim.force_dt) {
        std::ostringstream os;
        os << "dt = " << sim.dt << " s exceeds the current critical step " << est.dt_crit
           << " s by more than 10 % (impact speed " << v_imp << " m/s); lower run.dt or run.dt_safety";
        fail(os.str());
      }
    }
    if (s % sim.history_every == 0) {
      if (const std::optional<std::string> bad = out.sample()) fail(*bad);
      if (seconds_since(last_snapshot) >= 2.0) {
        snapshot(last_good, last_good_id);
        last_snapshot = std::chrono::steady_clock::now();
      }
    }
    if (out.frame_due(s)) out.write_frame();
    progress.update(sys.time(), s);
    if (s == options.interrupt_at_step) g_signal.store(SIGINT);
    if (const int sig = g_signal.load()) {
      checkpoint_now();
      progress.finish();
      out.close(seconds_since(t0));
      std::cerr << "brash: stopped by signal " << sig << " at t = " << sys.time() << " s, step " << s
                << "; history kept, checkpoint " << checkpoint_file.string()
                << " (continue with brash run --restart " << checkpoint_file.string() << ")\n";
      return 128 + sig;
    }
    if (scene.output.checkpoint_interval > 0.0 &&
        seconds_since(last_checkpoint) >= scene.output.checkpoint_interval)
      checkpoint_now();
    if (sim.calibration && sim.calibration->done()) {
      std::cerr << "brash: the specimen failed at t = " << sys.time() << " s; calibration test complete\n";
      break;
    }
  }
  const std::int64_t steps_done = sys.step_count();
  progress.update(sys.time(), steps_done, true);
  progress.finish();

  // 5. Close and summarize.
  const double wall = seconds_since(t0);
  out.close(wall);
  // Statistics of the stored series (docs/design/PHYSICS.md §4), the same numbers `brash stats` gives.
  std::vector<std::string> stats;
  std::string coefficient_text;
  RunReport rep;
  if (cs) {
    const RunLoadStatistics r =
        history_load_statistics(scene.output.dir / "history.h5", scene.output.spin_up);
    const char* names[3] = {"x", "y", "z"};
    rep.has_loads = true;
    for (int d = 0; d < 3; ++d) {
      const LoadStatistics& st = r.direction[std::size_t(d)];
      rep.loads[std::size_t(d)] = {st.mean, st.significant, st.maximum};
      if (d == 0 && r.coefficient_scale > 0.0) {
        std::ostringstream cs_text;
        cs_text.precision(10);
        cs_text << "\"force_coefficient_x\": {\"mean\": " << st.mean / r.coefficient_scale
                << ", \"significant\": " << st.significant / r.coefficient_scale
                << ", \"maximum\": " << st.maximum / r.coefficient_scale
                << ", \"scale\": " << r.coefficient_scale << ", \"basis\": \"" << r.coefficient_basis
                << "\"}";
        coefficient_text = cs_text.str();
      }
      std::ostringstream os;
      os.precision(10);
      os << "\"" << names[d] << "\": {\"mean\": " << st.mean << ", \"significant\": " << st.significant
         << ", \"maximum\": " << st.maximum << ", \"peaks\": " << st.n_peaks << "}";
      stats.push_back(os.str());
    }
  }
  if (!coefficient_text.empty()) stats.push_back(coefficient_text);
  std::optional<CalibrationResult> calib;
  if (sim.calibration) {
    calib = sim.calibration->result(sys);
    const bool bending = calib->test == "bending";
    std::cout.precision(4);
    std::cout << "calibration (" << (bending ? "three-point bending" : "uniaxial compression")
              << "): specimen " << (bending ? calib->span : calib->gauge) << " m "
              << (bending ? "span" : "gauge") << ", " << calib->width << " m x "
              << (bending ? calib->height : calib->depth) << " m section\n"
              << "  Young's modulus      " << calib->youngs_modulus / 1e9 << " GPa\n"
              << "  " << (bending ? "flexural strength    " : "compressive strength ")
              << calib->strength / 1e6 << " MPa at strain " << calib->strain_at_peak
              << (calib->failed ? "" : " (no failure: the peak so far)") << "\n  bonds broken         "
              << calib->bonds_broken << "\n";
  }
  const double wall_total = wall_before + wall;
  write_summary(scene.output.dir / "summary.json", scene, sim, steps_done, first_step, wall, wall_total,
                stats, calib ? &*calib : nullptr);
  if (report) {
    rep.wall_time = wall;
    rep.wall_time_total = wall_total;
    rep.simulated_time = sys.time();
    rep.steps = steps_done;
    rep.particles = std::int64_t(sys.particles().size());
    rep.bonds_broken = sys.n_bonds_broken();
    rep.particle_steps_per_second =
        wall > 0.0 ? double(rep.particles) * double(steps_done - first_step) / wall : 0.0;
    if (calib) {
      rep.has_calibration = true;
      rep.calibration_modulus = calib->youngs_modulus;
      rep.calibration_strength = calib->strength;
    }
    *report = rep;
  }
  if (sim.structure) {
    const coupling::CoupledStepper::Timing t = sim.structure->stepper->timing();
    if (t.step > 0.0)
      std::cerr << "brash: stepping " << t.step << " s: DEM " << 100.0 * t.dem() / t.step
                << " %, particle-structure contacts " << 100.0 * t.contacts / t.step << " %, structure "
                << 100.0 * t.structure / t.step << " %\n";
  }
  std::cerr << "brash: done in " << wall << " s; wrote " << (scene.output.dir / "history.h5").string()
            << " and " << (scene.output.dir / "summary.json").string() << "\n";
  return 0;
}

}  // namespace brash::app
