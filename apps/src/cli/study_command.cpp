// `brash study SCENE --vary KEY=V1,V2,... [--vary ...] [--seeds N] [-o DIR]` (docs/design/INTERFACE.md): runs the
// scene over the grid of the varied keys, N seeds each (run.seed = the scene's seed + 0 … N−1), and
// writes DIR/study.csv (one row per setting: each statistic's mean over the seeds with its 95 %
// confidence interval, beside wall time, steps, particles and particle-steps per second) and
// DIR/runs.csv (one row per run). Each run's own output is in DIR/runs/<setting>_seed<seed>/.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "brash/app/analysis/study_runs.h"
#include "brash/app/analysis/study_statistics.h"
#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"
#include "brash/app/output/checkpoint.h"
#include "brash/app/scene/scene.h"

namespace brash::app {
namespace {

struct Vary {
  std::string key;
  std::vector<std::string> values;
};

Vary parse_vary(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("study: --vary " + text + ": expected KEY=V1,V2,...");
  Vary v;
  v.key = text.substr(0, eq);
  v.values = split_top_level(text.substr(eq + 1));
  for (const std::string& s : v.values)
    if (s.empty()) throw InputError("study: --vary " + text + ": an empty value");
  return v;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The quantities of one run, by column name.
std::vector<std::pair<std::string, double>> quantities(const RunReport& r) {
  std::vector<std::pair<std::string, double>> q;
  if (r.has_loads) {
    const char* dir[3] = {"x", "y", "z"};
    const char* stat[3] = {"mean", "significant", "max"};
    for (int d = 0; d < 2; ++d)
      for (int s = 0; s < 3; ++s) q.emplace_back(std::string("F") + dir[d] + "_" + stat[s], r.loads[d][s]);
  }
  if (r.has_calibration) {
    q.emplace_back("youngs_modulus", r.calibration_modulus);
    q.emplace_back("strength", r.calibration_strength);
  }
  q.emplace_back("bonds_broken", double(r.bonds_broken));
  q.emplace_back("steps", double(r.steps));
  q.emplace_back("particles", double(r.particles));
  // A run continued from a checkpoint (--resume) costs all its parts; an old checkpoint that did not
  // record the earlier parts' time leaves this process's.
  const bool total = std::isfinite(r.wall_time_total) && r.wall_time_total > 0.0;
  q.emplace_back("wall_time", total ? r.wall_time_total : r.wall_time);
  q.emplace_back("particle_steps_per_second", total
                                                  ? double(r.particles) * double(r.steps) / r.wall_time_total
                                                  : r.particle_steps_per_second);
  return q;
}

}  // namespace

int study_command(const StudyOptions& o) {
  if (o.vary.empty()) throw InputError("study: expected at least one --vary KEY=V1,V2,...");
  if (o.seeds < 1) throw InputError("study: --seeds: expected 1 or more");
  std::vector<Vary> vary;
  for (const std::string& v : o.vary) vary.push_back(parse_vary(v));
  // The grid, last key fastest; every setting is read (and so validated) before anything runs.
  std::vector<std::vector<std::string>> grid{{}};
  for (const Vary& v : vary) {
    std::vector<std::vector<std::string>> next;
    for (const auto& g : grid)
      for (const std::string& value : v.values) {
        next.push_back(g);
        next.back().push_back(value);
      }
    grid.swap(next);
  }
  const Scene base = read_scene(o.common.scene, o.common.overrides);
  const std::filesystem::path dir = o.common.output_dir ? *o.common.output_dir : base.output.dir / "study";
  std::error_code ec;
  std::filesystem::create_directories(dir / "runs", ec);
  if (ec) throw InputError(dir.string() + ": cannot create the study directory (" + ec.message() + ")");
  auto overrides_of = [&](std::size_t g, int seed) {
    std::vector<std::string> ov = o.common.overrides;
    for (std::size_t k = 0; k < vary.size(); ++k) ov.push_back(vary[k].key + "=" + grid[g][k]);
    ov.push_back("run.seed=" + std::to_string(base.run.seed + seed));
    if (!o.keep_vtk) ov.push_back("output.vtk_interval=0.0");
    return ov;
  };
  for (std::size_t g = 0; g < grid.size(); ++g) (void)read_scene(o.common.scene, overrides_of(g, 0));

  // --resume: the runs runs.csv already holds are kept (written back first, unchanged).
  FinishedRuns finished;
  if (o.resume && std::filesystem::exists(dir / "runs.csv")) {
    std::vector<std::string> keys;
    for (const Vary& v : vary) keys.push_back(v.key);
    finished = read_runs_csv(dir / "runs.csv", keys);
    // The columns a run of this scene reports (loads with a structure, the calibration's results).
    RunReport probe;
    probe.has_loads = base.structure.present;
    probe.has_calibration = base.calibration.present;
    std::vector<std::string> expected;
    for (const auto& [n, v] : quantities(probe)) expected.push_back(n);
    if (!finished.columns.empty() && finished.columns != expected) {
      throw InputError((dir / "runs.csv").string() +
                       ": its columns are not those of this scene's runs; resume into "
                       "the directory of a study of the same scene");
    }
    for (const FinishedRun& f : finished.runs) {
      if (f.setting >= grid.size() || f.values != grid[f.setting]) {
        throw InputError(
            (dir / "runs.csv").string() + ": a run of setting " + std::to_string(f.setting) +
            " whose values are not this study's; resume with the same --vary values, in the same order");
      }
    }
  }
  std::ofstream runs_csv(dir / "runs.csv");
  if (!runs_csv) throw InputError((dir / "runs.csv").string() + ": cannot write");
  std::vector<std::string> columns = finished.columns;  // quantity names, from the first run
  auto write_header = [&] {
    runs_csv << "setting";
    for (const Vary& v : vary) runs_csv << "," << csv_field(v.key);
    runs_csv << ",seed";
    for (const std::string& n : columns) runs_csv << "," << n;
    runs_csv << "\n";
  };
  if (!columns.empty()) {
    write_header();
    for (const FinishedRun& f : finished.runs) runs_csv << f.line << "\n";
    runs_csv.flush();
  }
  std::vector<std::vector<std::vector<double>>> values(grid.size());  // [setting][quantity][seed]
  std::vector<int> failed(grid.size(), 0);
  const std::size_t n_runs = grid.size() * std::size_t(o.seeds);
  std::size_t run_no = 0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    for (int seed = 0; seed < o.seeds; ++seed) {
      ++run_no;
      std::ostringstream label;
      for (std::size_t k = 0; k < vary.size(); ++k)
        label << (k ? ", " : "") << vary[k].key << " = " << grid[g][k];
      std::cerr << "study: run " << run_no << " of " << n_runs << ": " << label.str() << ", seed "
                << base.run.seed + seed << "\n";
      const std::int64_t run_seed = base.run.seed + seed;
      const auto kept = std::find_if(finished.runs.begin(), finished.runs.end(), [&](const FinishedRun& f) {
        return f.setting == g && f.seed == run_seed;
      });
      if (kept != finished.runs.end()) {
        std::cerr << "study: run " << run_no << " kept from " << (dir / "runs.csv").string() << "\n";
        values[g].resize(columns.size());
        for (std::size_t k = 0; k < columns.size(); ++k) values[g][k].push_back(kept->quantities[k]);
        continue;
      }
      CommonOptions c = o.common;
      c.overrides = overrides_of(g, seed);
      char name[64];
      std::snprintf(name, sizeof name, "%03zu_seed%lld", g, static_cast<long long>(run_seed));
      c.output_dir = dir / "runs" / name;
      const std::filesystem::path checkpoint = *c.output_dir / "checkpoint.h5";
      if (o.resume && std::filesystem::exists(checkpoint)) {
        // An interrupted run continues from its checkpoint, which must be this run's.
        const RunIdentity id = read_checkpoint_identity(checkpoint);
        if (id.scene != std::filesystem::absolute(o.common.scene) || id.overrides != c.overrides) {
          throw InputError(checkpoint.string() +
                           ": the checkpoint is of another scene or other --set values than "
                           "this study's run " +
                           std::to_string(run_no) + "; remove it to run the run afresh");
        }
        std::cerr << "study: run " << run_no << " continues from " << checkpoint.string() << "\n";
        CommonOptions cont;
        cont.restart = checkpoint;
        cont.threads = o.common.threads;
        cont.force_dt = o.common.force_dt;
        c = cont;
      }
      RunReport r;
      int code = 0;
      try {
        code = run_command(c, &r);
      } catch (const InstabilityError& e) {
        std::cerr << "study: run " << run_no << " became unstable: " << e.what() << "\n";
        code = 3;
      }
      if (code == 130 || code == 143) return code;  // interrupted: stop the study
      if (code != 0) {
        ++failed[g];
        continue;
      }
      const auto q = quantities(r);  // the columns of a resumed runs.csv were checked to be these
      if (columns.empty()) {
        for (const auto& [n, v] : q) columns.push_back(n);
        write_header();
      }
      values[g].resize(columns.size());
      for (std::size_t k = 0; k < columns.size() && k < q.size(); ++k) values[g][k].push_back(q[k].second);
      runs_csv << g;
      for (const std::string& v : grid[g]) runs_csv << "," << csv_field(v);
      runs_csv << "," << run_seed;
      for (const auto& [n, v] : q) runs_csv << "," << num(v);
      runs_csv << "\n";
      runs_csv.flush();
    }
  }

  // study.csv: per setting, mean and 95 % half-width over the seeds (Student's t).
  std::ofstream out(dir / "study.csv");
  if (!out) throw InputError((dir / "study.csv").string() + ": cannot write");
  std::ostringstream head;
  for (std::size_t k = 0; k < vary.size(); ++k) head << (k ? "," : "") << csv_field(vary[k].key);
  head << ",seeds,failed";
  for (const std::string& n : columns) head << "," << n << "," << n << "_ci95";
  out << head.str() << "\n";
  std::printf("%s\n", head.str().c_str());
  for (std::size_t g = 0; g < grid.size(); ++g) {
    std::ostringstream row;
    for (std::size_t k = 0; k < vary.size(); ++k) row << (k ? "," : "") << csv_field(grid[g][k]);
    row << "," << o.seeds << "," << failed[g];
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const MeanInterval m = values[g].size() > k ? mean_interval(values[g][k]) : MeanInterval{NAN, NAN, 0};
      row << "," << num(m.mean) << "," << num(m.half_width);
    }
    out << row.str() << "\n";
    std::printf("%s\n", row.str().c_str());
  }
  std::cerr << "study: wrote " << (dir / "study.csv").string() << " and " << (dir / "runs.csv").string()
            << "\n";
  int n_failed = 0;
  for (int f : failed) n_failed += f;
  return n_failed == 0 ? 0 : 3;
}

}  // namespace brash::app
