// `brash run`: read the scene (or a checkpoint), build the system, step it, write history.h5, the
// VTK series, checkpoints and summary.json.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/cli/commands.h"
#include "brash/app/cli/run_loop.h"
#include "brash/app/errors.h"
#include "brash/app/output/checkpoint.h"
#include "brash/app/output/h5.h"
#include "brash/app/output/run_output.h"
#include "brash/app/output/summary.h"
#include "brash/app/setup/simulation.h"

namespace brash::app {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// What a run starts from: the options (a restart's taken from its checkpoint), the scene, and a
// restart's archive and identity.
struct RunStart {
  CommonOptions options;
  Scene scene;
  std::optional<MemoryArchive> restart;
  RunIdentity saved;
  std::optional<double> checkpoint_dt;
};

RunStart resolve_start(const CommonOptions& given) {
  RunStart r;
  r.options = given;
  CommonOptions& o = r.options;
  if (o.restart) {
    r.restart = read_checkpoint(*o.restart, r.saved);
    if (!o.scene.empty() || !o.overrides.empty() || o.output_dir) {
      throw InputError(
          "run --restart " + o.restart->string() +
          ": takes no scene, --set or -o (the checkpoint records them: " + r.saved.scene.string() + ")");
    }
    o.scene = r.saved.scene;
    o.overrides = r.saved.overrides;
    // The run continues where its checkpoint lies: the history and frames beside it are the ones it
    // matches. A run directory copied (to branch a run) or moved continues there, not in the
    // directory the run started in (which may be another process's).
    const std::filesystem::path here = o.restart->parent_path().empty() ? "." : o.restart->parent_path();
    std::error_code ec;
    if (!std::filesystem::equivalent(here, r.saved.output_dir, ec)) {
      std::cerr << "brash: note: continuing in " << here.string()
                << ", the checkpoint's directory (the run started in " << r.saved.output_dir.string()
                << ")\n";
    }
    o.output_dir = here;
    o.force_dt = o.force_dt || r.saved.force_dt;
    double dt = 0.0;
    try {
      r.restart->value("clock/dt", dt);
    } catch (const std::exception& e) {
      throw InputError(o.restart->string() + ": " + e.what());
    }
    r.checkpoint_dt = dt;
  }
  if (o.scene.empty()) throw InputError("run: expected a scene file (or --restart DIR/checkpoint.h5)");
  r.scene = read_scene(o.scene, o.overrides);
  if (o.output_dir) r.scene.output.dir = *o.output_dir;
  if (r.restart && r.scene.resolved_toml != r.saved.resolved_scene) {
    throw InputError(
        o.restart->string() + ": the scene " + r.saved.scene.string() +
        " (with its --set overrides) has changed since the checkpoint was written; restore it to "
        "continue");
  }
  for (const std::string& k : r.scene.unused_keys) std::cerr << "brash: warning: unused key " << k << "\n";
  const int threads = o.threads >= 0 ? o.threads : r.scene.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  return r;
}

void print_setup(const Scene& scene, const Simulation& sim) {
  const dem::DemSystem& sys = *sim.system;
  std::cerr << "brash: " << sys.particles().size() << " particles, " << sys.bonds().size()
            << " bonds, dt = " << sim.dt << " s (dt_crit = " << sim.estimate.dt_crit
            << " s, t_c = " << sim.estimate.contact_time << " s), " << sim.n_steps << " steps\n";
  if (const CoupledStructure* cs = sim.structure.get()) {
    std::cerr << "brash: structure " << to_string(scene.structure.model) << ", "
              << cs->built.model->mesh().triangles.size() << " triangles, " << cs->substeps
              << " DEM steps per structure step (coupling limit " << cs->coupling_limit << " s)\n";
  }
}

// Loads the checkpoint's state into `sim`, which prepare_simulation built from the same scene (and
// gave the checkpoint's dt where it lay within the tolerance of this build's).
void restore(Simulation& sim, MemoryArchive& restart, const std::filesystem::path& file) {
  dem::DemSystem& sys = *sim.system;
  try {
    sim.archive_state(restart);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  std::ostringstream os;
  os.precision(17);
  os << "the checkpoint's dt = " << sys.dt() << " s differs from this build's " << sim.dt_own << " s";
  if (sys.dt() != sim.dt) {
    os.precision(6);
    os << " by " << 100.0 * std::abs(sys.dt() - sim.dt_own) / sim.dt_own << " % (more than "
       << 100.0 * kRestartDtTolerance << " %); it belongs to another scene or time-step rule";
    throw InputError(file.string() + ": " + os.str());
  }
  if (sim.dt != sim.dt_own) {
    std::cerr << "brash: warning: " << os.str() << " (a checkpoint of another build); continuing with the "
              << "checkpoint's, and its step counts. The run will not repeat an uninterrupted run of either "
                 "build bit for bit\n";
  }
  std::cerr << "brash: restarting from " << file.string() << " at t = " << sys.time() << " s, step "
            << sys.step_count() << "\n";
}

void create_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(dir.string() + ": output.dir: cannot create the output directory (" + ec.message() +
                     ")");
  }
}

void print_calibration(const CalibrationResult& c) {
  const bool bending = c.test == "bending";
  std::cout.precision(4);
  std::cout << "calibration (" << (bending ? "three-point bending" : "uniaxial compression") << "): specimen "
            << (bending ? c.span : c.gauge) << " m " << (bending ? "span" : "gauge") << ", " << c.width
            << " m x " << (bending ? c.height : c.depth) << " m section\n"
            << "  Young's modulus      " << c.youngs_modulus / 1e9 << " GPa\n"
            << "  " << (bending ? "flexural strength    " : "compressive strength ") << c.strength / 1e6
            << " MPa at strain " << c.strain_at_peak << (c.failed ? "" : " (no failure: the peak so far)")
            << "\n  bonds broken         " << c.bonds_broken << "\n";
}

RunReport make_report(const Simulation& sim, const RunTimes& times,
                      const std::optional<RunLoadStatistics>& loads,
                      const std::optional<CalibrationResult>& calib) {
  const dem::DemSystem& sys = *sim.system;
  RunReport rep;
  rep.wall_time = times.wall;
  rep.wall_time_total = times.wall_total;
  rep.simulated_time = sys.time();
  rep.steps = sys.step_count();
  rep.particles = std::int64_t(sys.particles().size());
  rep.bonds_broken = sys.n_bonds_broken();
  rep.particle_steps_per_second =
      times.wall > 0.0 ? double(rep.particles) * double(rep.steps - times.first_step) / times.wall : 0.0;
  if (loads) {
    rep.has_loads = true;
    rep.loads = loads->direction;
  }
  if (calib) {
    rep.has_calibration = true;
    rep.calibration_modulus = calib->youngs_modulus;
    rep.calibration_strength = calib->strength;
  }
  return rep;
}

void print_timing(const Simulation& sim) {
  if (!sim.structure) return;
  const coupling::CoupledStepper::Timing t = sim.structure->stepper->timing();
  if (t.step > 0.0)
    std::cerr << "brash: stepping " << t.step << " s: DEM " << 100.0 * t.dem() / t.step
              << " %, particle-structure contacts " << 100.0 * t.contacts / t.step << " %, structure "
              << 100.0 * t.structure / t.step << " %\n";
}

// One line for a write that failed: the file, the time reached, what is kept. The history is
// flushed and closed first where it still can be (the failure may lie in another file).
OutputError output_failure(const std::string& what, const Simulation& sim, RunOutput* out,
                           const std::filesystem::path& checkpoint, double wall) {
  if (out) {
    try {
      out->close(wall);
    } catch (const std::exception&) {
    }
  }
  std::ostringstream os;
  os << what << "; the run stopped at t = " << sim.system->time() << " s, step " << sim.system->step_count()
     << "; kept: ";
  if (out && out->flushed_time() >= 0.0)
    os << out->history_file().string() << " (readable, to t = " << out->flushed_time() << " s)";
  else
    os << "no history";
  std::error_code ec;
  if (std::filesystem::exists(checkpoint, ec)) os << ", the last checkpoint " << checkpoint.string();
  return OutputError(os.str());
}

}  // namespace

int run_command(const CommonOptions& given, RunReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  RunLoop::install_signal_handlers();
  // 1. Scene: from the command line, or as the checkpoint recorded it.
  RunStart start = resolve_start(given);
  const Scene& scene = start.scene;
  // 2. System and time step; a restart's state.
  Simulation sim = prepare_simulation(scene, start.options.force_dt, start.checkpoint_dt);
  print_setup(scene, sim);
  if (start.restart) restore(sim, *start.restart, *start.options.restart);
  const std::int64_t first_step = sim.system->step_count();  // 0, or the checkpoint's step
  // Wall time of the earlier parts of a restarted run (NaN: a checkpoint that did not record it).
  const double wall_before = start.restart ? start.saved.wall_time : 0.0;
  // 3. Output and 4. step, stopping with exit 4 when a write fails.
  create_output_dir(scene.output.dir);
  const std::filesystem::path checkpoint_file = scene.output.dir / "checkpoint.h5";
  std::unique_ptr<RunOutput> out;
  try {
    out = std::make_unique<RunOutput>(scene, sim, start.restart ? &*start.restart : nullptr);
    if (!start.restart && out->frame_due(0)) out->write_frame();
    RunLoopSettings settings{
        checkpoint_file,
        RunIdentity{std::filesystem::absolute(start.options.scene), start.options.overrides,
                    std::filesystem::absolute(scene.output.dir), scene.resolved_toml, start.options.force_dt},
        wall_before,
        scene.output.checkpoint_interval,
        start.options.interrupt_at_step,
        t0};
    RunLoop loop(sim, *out, settings, start.restart ? &*start.restart : nullptr);
    start.restart.reset();
    if (const int sig = loop.run()) {
      out->close(seconds_since(t0));
      std::cerr << "brash: stopped by signal " << sig << " at t = " << sim.system->time() << " s, step "
                << sim.system->step_count() << "; history kept, checkpoint " << checkpoint_file.string()
                << " (continue with brash run --restart " << checkpoint_file.string() << ")\n";
      return 128 + sig;
    }
    out->close(seconds_since(t0));
  } catch (const h5::Error& e) {
    throw output_failure(e.what(), sim, out.get(), checkpoint_file, seconds_since(t0));
  } catch (const OutputError& e) {
    throw output_failure(e.what(), sim, out.get(), checkpoint_file, seconds_since(t0));
  }
  // 5. Statistics of the stored series (docs/design/PHYSICS.md §4, the numbers `brash stats` gives)
  //    and the summary.
  const RunTimes times{first_step, seconds_since(t0), wall_before + seconds_since(t0)};
  std::optional<RunLoadStatistics> loads;
  if (sim.structure) loads = history_load_statistics(scene.output.dir / "history.h5", scene.output.spin_up);
  std::optional<CalibrationResult> calib;
  if (sim.calibration) {
    calib = sim.calibration->result(*sim.system);
    print_calibration(*calib);
  }
  try {
    write_json(scene.output.dir / "summary.json", run_summary(scene, sim, times, loads, calib));
  } catch (const OutputError& e) {
    throw output_failure(e.what(), sim, out.get(), checkpoint_file, seconds_since(t0));
  }
  if (report) *report = make_report(sim, times, loads, calib);
  print_timing(sim);
  std::cerr << "brash: done in " << times.wall << " s; wrote " << (scene.output.dir / "history.h5").string()
            << " and " << (scene.output.dir / "summary.json").string() << "\n";
  return 0;
}

}  // namespace brash::app
