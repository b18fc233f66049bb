// A run in three parts (brash/app/cli/run_session.h): `brash run` and the Python module share it.
#include "brash/app/cli/run_session.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include <toml++/toml.h>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/errors.h"
#include "brash/app/output/h5.h"
#include "brash/app/output/summary.h"

namespace brash::app {
namespace {

// What a run starts from: the options (a restart's taken from its checkpoint), the scene, and a
// restart's archive and identity.
struct RunStart {
  CommonOptions options;
  Scene scene;
  std::optional<MemoryArchive> restart;
  RunIdentity saved;
  std::optional<double> checkpoint_dt;
};

std::string text_of(const toml::node& n) {
  std::ostringstream os;
  n.visit([&os](auto&& value) { os << value; });
  return os.str();
}

// A key of the scene now that the checkpoint's scene lacks: dotted as --set names it, its toml++
// path, its value.
struct AddedKey {
  std::string key, path, value;
};

// True when the resolved scene `now` holds every key of `saved` at the same value (arrays of tables
// index by index); the keys of `now` that `saved` lacks go to `added`.
bool covers(const toml::node& saved, const toml::node& now, const std::string& key, const std::string& path,
            std::vector<AddedKey>& added) {
  if (saved.is_table() && now.is_table()) {
    const toml::table &s = *saved.as_table(), &n = *now.as_table();
    for (auto&& [k, v] : s)
      if (!n.get(k.str())) return false;
    for (auto&& [k, v] : n) {
      const std::string name(k.str());
      const std::string sub = key.empty() ? name : key + "." + name,
                        sub_path = path.empty() ? name : path + "." + name;
      const toml::node* old = s.get(k.str());
      if (!old) {
        added.push_back({sub, sub_path, text_of(v)});
      } else if (!covers(*old, v, sub, sub_path, added)) {
        return false;
      }
    }
    return true;
  }
  if (saved.is_array_of_tables() && now.is_array_of_tables()) {
    const toml::array &s = *saved.as_array(), &n = *now.as_array();
    if (s.size() != n.size()) return false;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!covers(s[i], n[i], key + "." + std::to_string(i), path + "[" + std::to_string(i) + "]", added))
        return false;
    return true;
  }
  return text_of(saved) == text_of(now);
}

// A checkpoint written by an earlier build lacks the scene keys added since. The run continues
// when the scene now holds every key the checkpoint's scene holds, at the same value, and the keys
// it adds are neither in the scene file nor in its --set overrides (so they hold this build's
// defaults); the note names them. Returns false otherwise (the scene changed).
bool same_scene_but_new_defaults(const RunIdentity& saved, const Scene& now) {
  std::vector<AddedKey> added;
  try {
    const toml::table old = toml::parse(saved.resolved_scene), current = toml::parse(now.resolved_toml);
    if (!covers(old, current, "", "", added) || added.empty()) return false;
    const toml::table file = toml::parse_file(saved.scene.string());
    for (const AddedKey& a : added) {
      if (file.at_path(a.path)) return false;  // set in the file: the earlier build ignored it
      for (const std::string& o : saved.overrides)
        if (o.compare(0, a.key.size() + 1, a.key + "=") == 0) return false;
    }
  } catch (const toml::parse_error&) {
    return false;
  }
  std::cerr << "brash: note: the checkpoint was written by a build without";
  for (std::size_t i = 0; i < added.size(); ++i)
    std::cerr << (i == 0 ? " " : ", ") << added[i].key << " = " << added[i].value;
  std::cerr << "; the run continues with these defaults of this build\n";
  return true;
}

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
  if (r.restart && r.scene.resolved_toml != r.saved.resolved_scene &&
      !same_scene_but_new_defaults(r.saved, r.scene)) {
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
  for (std::size_t w = 0; w < sys.walls().size(); ++w) {
    const dem::Wall& wall = sys.walls()[w];
    if (!wall.far_field()) continue;
    std::cerr << "brash: wall." << w << " stands for " << wall.far_length
              << " m more sheet: impedance Z = " << wall.impedance << " N s/m, tau = " << wall.relaxation
              << " s (wave speed " << wall.far_length / wall.relaxation << " m/s)\n";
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
  const bool bending = c.test != "compression", notched = c.test == "notched_bending";
  std::cout.precision(4);
  std::cout << "calibration ("
            << (notched   ? "notched three-point bending"
                : bending ? "three-point bending"
                          : "uniaxial compression")
            << "): specimen " << (bending ? c.span : c.gauge) << " m " << (bending ? "span" : "gauge") << ", "
            << c.width << " m x " << (bending ? c.height : c.depth) << " m section";
  if (notched) std::cout << ", notch " << c.notch_depth << " m";
  std::cout << "\n  " << (notched ? "apparent modulus     " : "Young's modulus      ")
            << c.youngs_modulus / 1e9 << " GPa\n  "
            << (notched   ? "nominal strength     "
                : bending ? "flexural strength    "
                          : "compressive strength ")
            << c.strength / 1e6 << " MPa at strain " << c.strain_at_peak
            << (c.failed ? "" : " (no failure: the peak so far)") << "\n";
  if (notched) {
    std::cout << "  fracture toughness   " << c.fracture_toughness / 1e6 << " MPa m^0.5 (K_Q, Srawley 1976)\n"
              << "  work of fracture     " << c.work_of_fracture << " J/m^2 over the ligament " << c.ligament
              << " m (of which bond fracture " << c.fracture_energy << ")\n";
  }
  std::cout << "  bonds broken         " << c.bonds_broken << "\n";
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

}  // namespace

RunSession::RunSession(const CommonOptions& given) : t0_(std::chrono::steady_clock::now()) {
  // 1. Scene: from the options, or as the checkpoint recorded it.
  RunStart start = resolve_start(given);
  options_ = start.options;
  scene_ = std::move(start.scene);
  // 2. System and time step; a restart's state.
  sim_ = prepare_simulation(scene_, options_.force_dt, start.checkpoint_dt);
  print_setup(scene_, sim_);
  if (start.restart) restore(sim_, *start.restart, *options_.restart);
  first_step_ = sim_.system->step_count();  // 0, or the checkpoint's step
  // Wall time of the earlier parts of a restarted run (NaN: a checkpoint that did not record it).
  wall_before_ = start.restart ? start.saved.wall_time : 0.0;
  // 3. Output.
  create_output_dir(scene_.output.dir);
  checkpoint_file_ = scene_.output.dir / "checkpoint.h5";
  try {
    out_ = std::make_unique<RunOutput>(scene_, sim_, start.restart ? &*start.restart : nullptr);
    if (!start.restart && out_->frame_due(0)) out_->write_frame();
    RunLoopSettings settings{
        checkpoint_file_,
        RunIdentity{std::filesystem::absolute(options_.scene), options_.overrides,
                    std::filesystem::absolute(scene_.output.dir), scene_.resolved_toml, options_.force_dt},
        wall_before_,
        scene_.output.checkpoint_interval,
        options_.interrupt_at_step,
        t0_};
    loop_ = std::make_unique<RunLoop>(sim_, *out_, settings, start.restart ? &*start.restart : nullptr);
  } catch (const h5::Error& e) {
    output_failure(e.what());
  } catch (const OutputError& e) {
    output_failure(e.what());
  }
}

RunSession::~RunSession() = default;

// A write that fails (h5::Error from the HDF5 layer, OutputError) becomes output_failure's one line.
template <class F>
auto RunSession::guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const h5::Error& e) {
    output_failure(e.what());
  } catch (const OutputError& e) {
    output_failure(e.what());
  }
}

double RunSession::wall() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

int RunSession::advance() {
  return guarded([&] { return loop_->advance(); });
}

int RunSession::run() {
  return guarded([&] { return loop_->run(); });
}

void RunSession::stop(int sig) {
  guarded([&] { out_->close(wall()); });
  std::cerr << "brash: stopped by signal " << sig << " at t = " << sim_.system->time() << " s, step "
            << sim_.system->step_count() << "; history kept, checkpoint " << checkpoint_file_.string()
            << " (continue with brash run --restart " << checkpoint_file_.string() << ")\n";
}

RunReport RunSession::finish() {
  guarded([&] { out_->close(wall()); });
  // 5. Statistics of the stored series (docs/design/PHYSICS.md §4, the numbers `brash stats` gives)
  //    and the summary.
  const RunTimes times{first_step_, wall(), wall_before_ + wall()};
  std::optional<RunLoadStatistics> loads;
  if (sim_.structure)
    loads = history_load_statistics(scene_.output.dir / "history.h5", scene_.output.spin_up);
  std::optional<CalibrationResult> calib;
  if (sim_.calibration) {
    calib = sim_.calibration->result(*sim_.system);
    print_calibration(*calib);
  }
  guarded([&] {
    write_json(scene_.output.dir / "summary.json", run_summary(scene_, sim_, times, loads, calib));
  });
  print_timing(sim_);
  std::cerr << "brash: done in " << times.wall << " s; wrote " << (scene_.output.dir / "history.h5").string()
            << " and " << (scene_.output.dir / "summary.json").string() << "\n";
  return make_report(sim_, times, loads, calib);
}

// One line for a write that failed: the file, the time reached, what is kept. The history is
// flushed and closed first where it still can be (the failure may lie in another file).
void RunSession::output_failure(const std::string& what) {
  if (out_) {
    try {
      out_->close(wall());
    } catch (const std::exception&) {
    }
  }
  std::ostringstream os;
  os << what << "; the run stopped at t = " << sim_.system->time() << " s, step " << sim_.system->step_count()
     << "; kept: ";
  if (out_ && out_->flushed_time() >= 0.0)
    os << out_->history_file().string() << " (readable, to t = " << out_->flushed_time() << " s)";
  else
    os << "no history";
  std::error_code ec;
  if (std::filesystem::exists(checkpoint_file_, ec))
    os << ", the last checkpoint " << checkpoint_file_.string();
  throw OutputError(os.str());
}

}  // namespace brash::app
