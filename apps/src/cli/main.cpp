// brash: ice on cylindrical offshore structures. Command-line entry point (docs/design/INTERFACE.md).
#include <CLI/CLI.hpp>

#include <iostream>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"

namespace brash::app {
const char* const kVersion = "0.1.0";
}

int main(int argc, char** argv) {
  using namespace brash::app;
  CLI::App app{"brash: DEM ice acting on cylindrical offshore structures"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);

  auto add_common = [](CLI::App* cmd, CommonOptions& o, bool scene_required = true) {
    CLI::Option* scene = cmd->add_option("scene", o.scene, "scene file (TOML)");
    if (scene_required) scene->required();
    cmd->add_option("--set", o.overrides, "override a scene key: KEY=VALUE (value as in TOML)")
        ->allow_extra_args(false);
    cmd->add_option("--threads", o.threads, "OpenMP threads (default: run.threads; 0 = all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--force-dt", o.force_dt, "accept a dt above the critical step estimate");
  };
  CommonOptions run_opts, check_opts, modal_opts;
  std::string out_dir;
  CLI::App* run = app.add_subcommand("run", "run a scene; writes DIR/history.h5 and DIR/summary.json");
  add_common(run, run_opts, false);
  run->add_option("-o,--output", out_dir, "output directory (overrides output.dir)");
  std::string restart_file;
  run->add_option("--restart", restart_file,
                  "continue from DIR/checkpoint.h5 (no scene: the checkpoint names it)");
  run->add_option("--interrupt-at-step", run_opts.interrupt_at_step,
                  "testing: behave as if SIGINT arrived after step N (checkpoint, exit 130)");
  CLI::App* check =
      app.add_subcommand("check", "validate a scene and print counts, time steps and estimates");
  add_common(check, check_opts);

  CLI::App* modal =
      app.add_subcommand("modal", "natural frequencies and mode shapes: DIR/modes.h5, DIR/vtk/modes.pvd");
  add_common(modal, modal_opts);
  std::string modal_dir;
  modal->add_option("-o,--output", modal_dir, "output directory (overrides output.dir)");
  StudyOptions study_opts;
  CLI::App* study = app.add_subcommand(
      "study", "run a scene over a grid of settings and seeds; DIR/study.csv with 95 % intervals");
  add_common(study, study_opts.common);
  std::string study_dir;
  study->add_option("-o,--output", study_dir, "study directory (default: output.dir/study)");
  study
      ->add_option("--vary", study_opts.vary,
                   "KEY=V1,V2,... (several make a grid; values split at top-level commas)")
      ->allow_extra_args(false);
  study->add_option("--seeds", study_opts.seeds, "runs per setting, run.seed = the scene's + 0 … N−1")
      ->check(CLI::PositiveNumber);
  study->add_flag("--keep-vtk", study_opts.keep_vtk,
                  "keep the scene's VTK output in each run (default: none)");
  study->add_flag(
      "--resume", study_opts.resume,
      "continue the study in DIR: keep the runs DIR/runs.csv holds, continue a run from its checkpoint, "
      "run the rest (also: more --seeds for a finished study)");
  StatsOptions stats_opts;
  CLI::App* stats =
      app.add_subcommand("stats", "ice-load statistics of a finished run (mean, significant, maximum)");
  stats->add_option("history", stats_opts.history, "DIR/history.h5")->required();
  stats->add_option("--from", stats_opts.from, "start of the analysis window, s (default: output.spin_up)");
  stats->add_option("--to", stats_opts.to, "end of the analysis window, s (default: the end of the run)");
  CLI::App* mesh = app.add_subcommand("mesh", "make structure meshes through gmsh");
  mesh->require_subcommand(1);
  MeshCylinderOptions cyl;
  CLI::App* cylinder =
      mesh->add_subcommand("cylinder", "a cylinder mid-surface mesh (axis along z, groups base, top, wall)");
  cylinder->add_option("--outer-diameter", cyl.outer_diameter, "outer diameter D, m")->required();
  cylinder
      ->add_option("--thickness", cyl.thickness,
                   "wall thickness T, m (the mesh is the mid-surface, D − T across)")
      ->required();
  cylinder->add_option("--height", cyl.height, "height H, m")->required();
  cylinder->add_option("--base-z", cyl.base_z, "z of the base, m")->required();
  cylinder->add_option("--elements", cyl.elements, "about this many triangles")->required();
  cylinder->add_option("--waterline-band", cyl.waterline_band,
                       "height of a refined band (group waterline), m");
  cylinder->add_option("--waterline-z", cyl.waterline_z, "centre of the waterline band, m");
  cylinder->add_option("-o,--output", cyl.output, "output .msh file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (!out_dir.empty()) run_opts.output_dir = out_dir;
    if (!restart_file.empty()) run_opts.restart = restart_file;
    if (!modal_dir.empty()) modal_opts.output_dir = modal_dir;
    if (*run) return run_command(run_opts);
    if (*check) return check_command(check_opts);
    if (*cylinder) return mesh_cylinder_command(cyl);
    if (*modal) return modal_command(modal_opts);
    if (*stats) return stats_command(stats_opts);
    if (*study) {
      if (!study_dir.empty()) study_opts.common.output_dir = study_dir;
      return study_command(study_opts);
    }
  } catch (const InputError& e) {
    std::cerr << "brash: error: " << e.what() << "\n";
    return 2;
  } catch (const InstabilityError& e) {
    std::cerr << "brash: " << e.what() << "\n";
    return 3;
  } catch (const OutputError& e) {
    std::cerr << "brash: error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "brash: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
