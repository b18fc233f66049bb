// `brash study SCENE --vary KEY=V1,V2,... [--vary ...] [--seeds N] [-o DIR]` (docs/design/INTERFACE.md): runs the
// scene over the grid of the varied keys, N seeds each (run.seed = the scene's seed + 0 … N−1), and
// writes DIR/study.csv (one row per setting: each statistic's mean over the seeds with its 95 %
// confidence interval, beside wall time, steps, particles and particle-steps per second) and
// DIR/runs.csv (one row per run). Each run's own output is in DIR/runs/<setting>_seed<seed>/.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "brash/app/analysis/study_runs.h"
#include "brash/app/analysis/study_statistics.h"
#include "brash/app/cli/commands.h"
#include "brash/app/cli/ranks.h"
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
    // docs/design/PHYSICS.md §4: mean = mean of the peaks, significant = their highest third.
    const char* dir[2] = {"x", "y"};
    for (std::size_t d = 0; d < 2; ++d) {
      const LoadStatistics& s = r.loads[d];
      const std::string F = std::string("F") + dir[d] + "_";
      q.emplace_back(F + "mean", s.mean);
      q.emplace_back(F + "significant", s.significant);
      q.emplace_back(F + "max", s.maximum);
      q.emplace_back(F + "time_mean", s.time_mean);
      q.emplace_back(F + "peaks", double(s.n_peaks));
      q.emplace_back(F + "peaks_per_minute", s.window > 0.0 ? 60.0 * s.n_peaks / s.window : 0.0);
      q.emplace_back(F + "loaded_fraction", s.loaded_fraction);
    }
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

// The grid of settings, last key fastest.
std::vector<std::vector<std::string>> setting_grid(const std::vector<Vary>& vary) {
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
  return grid;
}

// One study: its settings, its runs so far, its two tables.
class Study {
 public:
  explicit Study(const StudyOptions& o);
  // --resume: the runs runs.csv already holds are kept (written back first, unchanged), and those
  // of an interrupted study over ranks (runs.rank<r>.csv) with them.
  void resume();
  // Runs every setting and seed not kept (on several ranks, this rank's share: run k goes to rank
  // (k − 1) mod size); returns 130/143 when interrupted, else 0.
  int run_all();
  // On several ranks: every rank's rows gathered into runs.csv (in setting and seed order) and the
  // failures summed, on rank 0. Returns false on the other ranks (they write no table).
  bool gather();
  // study.csv: per setting, mean and 95 % half-width over the seeds (Student's t). Returns the
  // number of failed runs.
  int write_study_csv();

 private:
  // runs.csv or a rank's file, checked to be of this study (columns and settings).
  FinishedRuns read_checked(const std::filesystem::path& file) const;
  std::vector<std::string> expected_columns() const;  // the quantities a run of this scene reports
  std::filesystem::path rank_file(int rank) const {
    return dir_ / ("runs.rank" + std::to_string(rank) + ".csv");
  }
  // The rank files in the study directory (of any earlier rank count).
  std::vector<std::filesystem::path> rank_files() const;
  std::vector<std::string> overrides_of(std::size_t g, int seed) const;
  void write_header();
  // Returns the exit code of an interrupted run (130/143), else 0.
  int run_one(std::size_t g, int seed, std::size_t run_no);
  CommonOptions continuation(CommonOptions c, std::size_t run_no) const;
  void record(std::size_t g, std::int64_t run_seed, const RunReport& r);
  std::string row_line(std::size_t g, std::int64_t run_seed, const std::vector<double>& q) const;

  const StudyOptions& o_;
  std::vector<Vary> vary_;
  std::vector<std::vector<std::string>> grid_;
  Scene base_;
  std::filesystem::path dir_;
  FinishedRuns finished_;
  std::ofstream runs_csv_;
  std::vector<std::string> columns_;                      // quantity names, from the first run
  std::vector<std::vector<std::vector<double>>> values_;  // [setting][quantity][seed]
  std::vector<double> own_;  // this rank's runs, each: setting, seed, its quantities (full precision)
  std::vector<int> failed_;
};

Study::Study(const StudyOptions& o) : o_(o) {
  if (o.vary.empty()) throw InputError("study: expected at least one --vary KEY=V1,V2,...");
  if (o.seeds < 1) throw InputError("study: --seeds: expected 1 or more");
  for (const std::string& v : o.vary) vary_.push_back(parse_vary(v));
  grid_ = setting_grid(vary_);
  base_ = read_scene(o.common.scene, o.common.overrides);
  dir_ = o.common.output_dir ? *o.common.output_dir : base_.output.dir / "study";
  std::error_code ec;
  std::filesystem::create_directories(dir_ / "runs", ec);
  if (ec) throw InputError(dir_.string() + ": cannot create the study directory (" + ec.message() + ")");
  // Every setting is read (and so validated) before anything runs.
  for (std::size_t g = 0; g < grid_.size(); ++g) (void)read_scene(o.common.scene, overrides_of(g, 0));
  values_.resize(grid_.size());
  failed_.assign(grid_.size(), 0);
}

std::vector<std::string> Study::overrides_of(std::size_t g, int seed) const {
  std::vector<std::string> ov = o_.common.overrides;
  for (std::size_t k = 0; k < vary_.size(); ++k) ov.push_back(vary_[k].key + "=" + grid_[g][k]);
  ov.push_back("run.seed=" + std::to_string(base_.run.seed + seed));
  if (!o_.keep_vtk) ov.push_back("output.vtk_interval=0.0");
  return ov;
}

std::vector<std::string> Study::expected_columns() const {
  // The columns a run of this scene reports (loads with a structure, the calibration's results).
  RunReport probe;
  probe.has_loads = base_.structure.present;
  probe.has_calibration = base_.calibration.present;
  std::vector<std::string> out;
  for (const auto& [n, v] : quantities(probe)) out.push_back(n);
  return out;
}

FinishedRuns Study::read_checked(const std::filesystem::path& file) const {
  std::vector<std::string> keys;
  for (const Vary& v : vary_) keys.push_back(v.key);
  FinishedRuns f = read_runs_csv(file, keys);
  if (!f.columns.empty() && f.columns != expected_columns()) {
    throw InputError(file.string() +
                     ": its columns are not those of this scene's runs; resume into the directory of a study "
                     "of the same scene");
  }
  for (const FinishedRun& r : f.runs) {
    if (r.setting >= grid_.size() || r.values != grid_[r.setting]) {
      throw InputError(file.string() + ": a run of setting " + std::to_string(r.setting) +
                       " whose values are not this study's; resume with the same --vary values, in the same "
                       "order");
    }
  }
  return f;
}

std::vector<std::filesystem::path> Study::rank_files() const {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("runs.rank", 0) == 0 && e.path().extension() == ".csv") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Study::resume() {
  const std::filesystem::path file = dir_ / "runs.csv";
  const Ranks& rk = ranks();
  if (o_.resume) {
    if (std::filesystem::exists(file)) finished_ = read_checked(file);
    for (const std::filesystem::path& f : rank_files()) {  // an interrupted study over ranks
      FinishedRuns more = read_checked(f);
      if (finished_.columns.empty()) finished_.columns = more.columns;
      for (FinishedRun& r : more.runs) finished_.runs.push_back(std::move(r));
    }
  }
  // Rank 0 writes runs.csv back with what was kept (and removes the rank files it took in) once
  // every rank has read them; then every other rank opens its own file.
  ranks_barrier();
  if (rk.rank == 0) {
    runs_csv_.open(file);
    if (!runs_csv_) throw OutputError(file.string() + ": cannot write");
    for (const std::filesystem::path& f : rank_files()) std::filesystem::remove(f);
  }
  ranks_barrier();
  if (rk.rank != 0) {
    runs_csv_.open(rank_file(rk.rank));
    if (!runs_csv_) throw OutputError(rank_file(rk.rank).string() + ": cannot write");
  }
  columns_ = finished_.columns;
  if (!columns_.empty()) {
    write_header();
    if (rk.rank == 0)
      for (const FinishedRun& f : finished_.runs) runs_csv_ << f.line << "\n";
    runs_csv_.flush();
  }
}

void Study::write_header() {
  runs_csv_ << "setting";
  for (const Vary& v : vary_) runs_csv_ << "," << csv_field(v.key);
  runs_csv_ << ",seed";
  for (const std::string& n : columns_) runs_csv_ << "," << n;
  runs_csv_ << "\n";
}

int Study::run_all() {
  const Ranks& rk = ranks();
  std::size_t run_no = 0;
  for (std::size_t g = 0; g < grid_.size(); ++g)
    for (int seed = 0; seed < o_.seeds; ++seed) {
      ++run_no;
      if (int((run_no - 1) % std::size_t(rk.size)) != rk.rank) continue;
      if (const int code = run_one(g, seed, run_no)) return code;
    }
  return 0;
}

bool Study::gather() {
  const Ranks& rk = ranks();
  if (rk.size == 1) return true;
  runs_csv_.close();
  failed_ = ranks_sum(failed_);
  // Every rank's runs at full precision (as the serial study keeps them), with the kept runs' rows.
  const std::vector<std::vector<double>> runs = ranks_gather(own_);
  if (rk.rank != 0) return false;
  if (columns_.empty()) columns_ = expected_columns();  // rank 0 ran nothing
  struct Row {
    std::size_t setting;
    std::int64_t seed;
    std::vector<double> q;
    std::string line;
  };
  std::vector<Row> rows;
  for (const FinishedRun& f : finished_.runs) rows.push_back({f.setting, f.seed, f.quantities, f.line});
  const std::size_t width = 2 + columns_.size();
  for (const std::vector<double>& r : runs)
    for (std::size_t k = 0; k + width <= r.size(); k += width) {
      Row row{std::size_t(r[k]), std::int64_t(r[k + 1]), {r.begin() + k + 2, r.begin() + k + width}, {}};
      row.line = row_line(row.setting, row.seed, row.q);
      rows.push_back(std::move(row));
    }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.setting != b.setting ? a.setting < b.setting : a.seed < b.seed;
  });
  const std::filesystem::path file = dir_ / "runs.csv";
  runs_csv_.open(file);
  if (!runs_csv_) throw OutputError(file.string() + ": cannot write");
  write_header();
  for (auto& v : values_) v.clear();
  for (const Row& row : rows) {
    runs_csv_ << row.line << "\n";
    values_[row.setting].resize(columns_.size());
    for (std::size_t k = 0; k < columns_.size() && k < row.q.size(); ++k)
      values_[row.setting][k].push_back(row.q[k]);
  }
  runs_csv_.close();
  for (int r = 1; r < rk.size; ++r) std::filesystem::remove(rank_file(r));
  return true;
}

// An interrupted run continues from its checkpoint, which must be this run's.
CommonOptions Study::continuation(CommonOptions c, std::size_t run_no) const {
  const std::filesystem::path checkpoint = *c.output_dir / "checkpoint.h5";
  if (!o_.resume || !std::filesystem::exists(checkpoint)) return c;
  const RunIdentity id = read_checkpoint_identity(checkpoint);
  if (id.scene != std::filesystem::absolute(o_.common.scene) || id.overrides != c.overrides) {
    throw InputError(checkpoint.string() +
                     ": the checkpoint is of another scene or other --set values than this study's run " +
                     std::to_string(run_no) + "; remove it to run the run afresh");
  }
  std::cerr << "study: run " << run_no << " continues from " << checkpoint.string() << "\n";
  CommonOptions cont;
  cont.restart = checkpoint;
  cont.threads = o_.common.threads;
  cont.force_dt = o_.common.force_dt;
  return cont;
}

int Study::run_one(std::size_t g, int seed, std::size_t run_no) {
  const std::int64_t run_seed = base_.run.seed + seed;
  std::ostringstream label;
  for (std::size_t k = 0; k < vary_.size(); ++k)
    label << (k ? ", " : "") << vary_[k].key << " = " << grid_[g][k];
  std::cerr << "study: run " << run_no << " of " << grid_.size() * std::size_t(o_.seeds) << ": "
            << label.str() << ", seed " << run_seed;
  if (ranks().size > 1) std::cerr << " (rank " << ranks().rank << " of " << ranks().size << ")";
  std::cerr << "\n";
  const auto kept = std::find_if(finished_.runs.begin(), finished_.runs.end(),
                                 [&](const FinishedRun& f) { return f.setting == g && f.seed == run_seed; });
  if (kept != finished_.runs.end()) {
    std::cerr << "study: run " << run_no << " kept from " << (dir_ / "runs.csv").string() << "\n";
    values_[g].resize(columns_.size());
    for (std::size_t k = 0; k < columns_.size(); ++k) values_[g][k].push_back(kept->quantities[k]);
    return 0;
  }
  CommonOptions c = o_.common;
  c.overrides = overrides_of(g, seed);
  char name[64];
  std::snprintf(name, sizeof name, "%03zu_seed%lld", g, static_cast<long long>(run_seed));
  c.output_dir = dir_ / "runs" / name;
  c = continuation(c, run_no);
  RunReport r;
  int code = 0;
  try {
    code = run_command(c, &r);
  } catch (const InstabilityError& e) {
    std::cerr << "study: run " << run_no << " became unstable: " << e.what() << "\n";
    code = 3;
  } catch (const InputError& e) {
    // Every setting was read before the study began: what is refused now is refused by the run
    // (a generator refusing an upstream strip mid-run): the run failed, the study goes on.
    std::cerr << "study: run " << run_no << " failed: " << e.what() << "\n";
    code = 2;
  }
  if (code == 130 || code == 143) return code;  // interrupted: stop the study
  if (code != 0) {
    ++failed_[g];
    return 0;
  }
  record(g, run_seed, r);
  return 0;
}

void Study::record(std::size_t g, std::int64_t run_seed, const RunReport& r) {
  const auto q = quantities(r);  // the columns of a resumed runs.csv were checked to be these
  if (columns_.empty()) {
    for (const auto& [n, v] : q) columns_.push_back(n);
    write_header();
  }
  values_[g].resize(columns_.size());
  for (std::size_t k = 0; k < columns_.size() && k < q.size(); ++k) values_[g][k].push_back(q[k].second);
  std::vector<double> v;
  for (const auto& [n, x] : q) v.push_back(x);
  runs_csv_ << row_line(g, run_seed, v) << "\n";
  runs_csv_.flush();
  own_.push_back(double(g));
  own_.push_back(double(run_seed));
  own_.insert(own_.end(), v.begin(), v.end());
}

std::string Study::row_line(std::size_t g, std::int64_t run_seed, const std::vector<double>& q) const {
  std::ostringstream line;
  line << g;
  for (const std::string& v : grid_[g]) line << "," << csv_field(v);
  line << "," << run_seed;
  for (double v : q) line << "," << num(v);
  return line.str();
}

int Study::write_study_csv() {
  std::ofstream out(dir_ / "study.csv");
  if (!out) throw OutputError((dir_ / "study.csv").string() + ": cannot write");
  std::ostringstream head;
  for (std::size_t k = 0; k < vary_.size(); ++k) head << (k ? "," : "") << csv_field(vary_[k].key);
  head << ",seeds,failed";
  for (const std::string& n : columns_) head << "," << n << "," << n << "_ci95";
  out << head.str() << "\n";
  std::printf("%s\n", head.str().c_str());
  for (std::size_t g = 0; g < grid_.size(); ++g) {
    std::ostringstream row;
    for (std::size_t k = 0; k < vary_.size(); ++k) row << (k ? "," : "") << csv_field(grid_[g][k]);
    row << "," << o_.seeds << "," << failed_[g];
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      const MeanInterval m = values_[g].size() > k ? mean_interval(values_[g][k]) : MeanInterval{NAN, NAN, 0};
      row << "," << num(m.mean) << "," << num(m.half_width);
    }
    out << row.str() << "\n";
    std::printf("%s\n", row.str().c_str());
  }
  std::cerr << "study: wrote " << (dir_ / "study.csv").string() << " and " << (dir_ / "runs.csv").string()
            << "\n";
  int n_failed = 0;
  for (int f : failed_) n_failed += f;
  return n_failed;
}

}  // namespace

int study_command(const StudyOptions& o) {
  // 1. The settings, every one read and validated; 2. the runs kept from an earlier part;
  // 3. the runs; 4. the table.
  Study study(o);
  study.resume();
  if (const int code = study.run_all()) return code;
  if (!study.gather()) return 0;  // a rank other than 0: rank 0 writes the table
  return study.write_study_csv() == 0 ? 0 : 3;
}

}  // namespace brash::app
