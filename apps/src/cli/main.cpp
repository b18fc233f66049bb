// brash: ice on cylindrical offshore structures. Command-line entry point (docs/design/INTERFACE.md).
#include <CLI/CLI.hpp>

#include <iostream>

#include "brash/app/cli/commands.h"
#include "brash/app/cli/ranks.h"
#include "brash/app/errors.h"
#include "brash/app/scene/schema.h"

namespace brash::app {
namespace {

// Every command's options, filled by CLI11.
struct Commands {
  CommonOptions run, check, modal;
  std::string run_dir, restart_file, modal_dir, study_dir;
  StudyOptions study;
  StatsOptions stats;
  MeshCylinderOptions cylinder;
  ViewOptions view;
  std::string view_png;
  std::string schema_page = "scenes";
  double view_time = -1.0;
  CLI::App *run_cmd = nullptr, *check_cmd = nullptr, *modal_cmd = nullptr, *study_cmd = nullptr,
           *stats_cmd = nullptr, *cylinder_cmd = nullptr, *schema_cmd = nullptr, *view_cmd = nullptr;
};

void add_common(CLI::App* cmd, CommonOptions& o, bool scene_required = true) {
  CLI::Option* scene = cmd->add_option("scene", o.scene, "scene file (TOML)");
  if (scene_required) scene->required();
  cmd->add_option("--set", o.overrides, "override a scene key: KEY=VALUE (value as in TOML)")
      ->allow_extra_args(false);
  cmd->add_option("--threads", o.threads, "OpenMP threads (default: run.threads; 0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--force-dt", o.force_dt, "accept a dt above the critical step estimate");
}

void add_run_check_modal(CLI::App& app, Commands& c) {
  c.run_cmd = app.add_subcommand("run", "run a scene; writes DIR/history.h5 and DIR/summary.json");
  add_common(c.run_cmd, c.run, false);
  c.run_cmd->add_option("-o,--output", c.run_dir, "output directory (overrides output.dir)");
  c.run_cmd->add_option("--restart", c.restart_file,
                        "continue from DIR/checkpoint.h5 (no scene: the checkpoint names it)");
  c.run_cmd->add_option("--interrupt-at-step", c.run.interrupt_at_step,
                        "testing: behave as if SIGINT arrived after step N (checkpoint, exit 130)");
  c.check_cmd = app.add_subcommand("check", "validate a scene and print counts, time steps and estimates");
  add_common(c.check_cmd, c.check);
  c.modal_cmd =
      app.add_subcommand("modal", "natural frequencies and mode shapes: DIR/modes.h5, DIR/vtk/modes.pvd");
  add_common(c.modal_cmd, c.modal);
  c.modal_cmd->add_option("-o,--output", c.modal_dir, "output directory (overrides output.dir)");
}

void add_study_stats(CLI::App& app, Commands& c) {
  c.study_cmd = app.add_subcommand(
      "study", "run a scene over a grid of settings and seeds; DIR/study.csv with 95 % intervals");
  add_common(c.study_cmd, c.study.common);
  c.study_cmd->add_option("-o,--output", c.study_dir, "study directory (default: output.dir/study)");
  c.study_cmd
      ->add_option("--vary", c.study.vary,
                   "KEY=V1,V2,... (several make a grid; values split at top-level commas)")
      ->allow_extra_args(false);
  c.study_cmd->add_option("--seeds", c.study.seeds, "runs per setting, run.seed = the scene's + 0 … N−1")
      ->check(CLI::PositiveNumber);
  c.study_cmd->add_flag("--keep-vtk", c.study.keep_vtk,
                        "keep the scene's VTK output in each run (default: none)");
  c.study_cmd->add_flag(
      "--resume", c.study.resume,
      "continue the study in DIR: keep the runs DIR/runs.csv holds, continue a run from its "
      "checkpoint, run the rest (also: more --seeds for a finished study)");
  c.stats_cmd = app.add_subcommand(
      "stats", "ice-load statistics of a finished run (mean of peaks, significant, maximum, time mean)");
  c.stats_cmd->add_option("history", c.stats.history, "DIR/history.h5")->required();
  c.stats_cmd->add_option("--from", c.stats.from,
                          "start of the analysis window, s (default: output.spin_up)");
  c.stats_cmd->add_option("--to", c.stats.to, "end of the analysis window, s (default: the end of the run)");
  c.stats_cmd->add_option("--threshold", c.stats.threshold,
                          "peak threshold, a fraction in (0, 1) of the largest interval average "
                          "(default: the run's statistics.peak_threshold)");
  c.stats_cmd->add_flag("--json", c.stats.json, "print the statistics as summary.json's ice_load_statistics");
}

void add_mesh(CLI::App& app, Commands& c) {
  CLI::App* mesh = app.add_subcommand("mesh", "make structure meshes through gmsh");
  mesh->require_subcommand(1);
  MeshCylinderOptions& cyl = c.cylinder;
  c.cylinder_cmd =
      mesh->add_subcommand("cylinder", "a cylinder mid-surface mesh (axis along z, groups base, top, wall)");
  CLI::App* m = c.cylinder_cmd;
  m->add_option("--outer-diameter", cyl.outer_diameter, "outer diameter D, m")->required();
  m->add_option("--thickness", cyl.thickness,
                "wall thickness T, m (the mesh is the mid-surface, D − T across)")
      ->required();
  m->add_option("--height", cyl.height, "height H, m")->required();
  m->add_option("--base-z", cyl.base_z, "z of the base, m")->required();
  m->add_option("--elements", cyl.elements, "about this many triangles")->required();
  m->add_option("--waterline-band", cyl.waterline_band, "height of a refined band (group waterline), m");
  m->add_option("--waterline-z", cyl.waterline_z, "centre of the waterline band, m");
  m->add_option("-o,--output", cyl.output, "output .msh file")->required();
  c.schema_cmd = app.add_subcommand(
      "schema", "print the scene keys of one page (docs/scenes.md, scenes-ice.md, scenes-structure.md)");
  c.schema_cmd->add_option("--page", c.schema_page, "scenes (default), ice or structure")
      ->check(CLI::IsMember({"scenes", "ice", "structure"}));
  c.view_cmd = app.add_subcommand("view", "write RUN_DIR/view.py, a ParaView state of the run's VTK series");
  c.view_cmd->add_option("run_dir", c.view.run_dir, "a run directory with vtk/particles.pvd")->required();
  c.view_cmd->add_option("--png", c.view_png, "render a frame to FILE headless through ParaView's pvpython");
  c.view_cmd->add_option("--time", c.view_time, "the frame's time, s (default: the last frame)");
}

int dispatch(Commands& c) {
  if (!c.run_dir.empty()) c.run.output_dir = c.run_dir;
  if (!c.restart_file.empty()) c.run.restart = c.restart_file;
  if (!c.modal_dir.empty()) c.modal.output_dir = c.modal_dir;
  if (!c.study_dir.empty()) c.study.common.output_dir = c.study_dir;
  if (ranks().size > 1 && !*c.study_cmd) {
    throw InputError("started on " + std::to_string(ranks().size) +
                     " ranks: only `brash study` spreads its work over ranks (its runs, one rank each); "
                     "run the other commands without mpirun");
  }
  if (*c.run_cmd) return run_command(c.run);
  if (*c.check_cmd) return check_command(c.check);
  if (*c.cylinder_cmd) return mesh_cylinder_command(c.cylinder);
  if (*c.modal_cmd) return modal_command(c.modal);
  if (*c.stats_cmd) return stats_command(c.stats);
  if (*c.study_cmd) return study_command(c.study);
  if (*c.view_cmd) {
    if (!c.view_png.empty()) c.view.png = c.view_png;
    if (c.view_time >= 0.0) c.view.time = c.view_time;
    return view_command(c.view);
  }
  if (*c.schema_cmd) {
    std::cout << schema::markdown(c.schema_page);
    return 0;
  }
  return 0;
}

}  // namespace
}  // namespace brash::app

namespace {
// The exit code of a command on its rank: with several ranks, an error on one stops them all (the
// others would wait for it at the study's end); MPI ends after the last collective.
int finish(int code) {
  if (code != 0 && brash::app::ranks().size > 1 && code != 3) brash::app::abort_ranks(code);
  brash::app::stop_ranks();
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace brash::app;
  // 0. The ranks of an MPI launch (one without one).
  try {
    start_ranks(&argc, &argv);
  } catch (const InputError& e) {
    std::cerr << "brash: error: " << e.what() << "\n";
    return 2;
  }
  // 1. The command line.
  CLI::App app{"brash: DEM ice acting on cylindrical offshore structures"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  Commands c;
  add_run_check_modal(app, c);
  add_study_stats(app, c);
  add_mesh(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return finish(code == 0 ? 0 : 2);
  }
  // 2. The command, its errors mapped to the exit codes of docs/design/INTERFACE.md.
  try {
    return finish(dispatch(c));
  } catch (const InputError& e) {
    std::cerr << "brash: error: " << e.what() << "\n";
    return finish(2);
  } catch (const InstabilityError& e) {
    std::cerr << "brash: " << e.what() << "\n";
    return finish(3);
  } catch (const OutputError& e) {
    std::cerr << "brash: error: " << e.what() << "\n";
    return finish(4);
  } catch (const std::exception& e) {
    std::cerr << "brash: internal error: " << e.what() << "\n";
    return finish(1);
  }
}
