#pragma once
// A run of a scene as `brash run` makes it, in three parts: open (the scene or a checkpoint, the
// system, the outputs), advance step by step (the run loop's guards, history samples, VTK frames and
// checkpoints), finish (history closed, statistics, summary.json). `brash run` and the Python module
// (python/) share it, so a run stepped from Python writes the CLI's history bit for bit.
#include <cstdint>
#include <memory>
#include <optional>

#include "brash/app/cli/commands.h"
#include "brash/app/cli/run_loop.h"
#include "brash/app/output/checkpoint.h"
#include "brash/app/output/run_output.h"
#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"

namespace brash::app {

class RunSession {
 public:
  // Reads the scene (or the checkpoint of --restart), builds the system, opens the outputs. Throws
  // InputError (bad input) or OutputError (an output that cannot be written).
  explicit RunSession(const CommonOptions& options);
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  // One step with its guards and outputs: 0 to go on, a signal number when a signal stopped it
  // (checkpoint written), −1 when a calibration test is complete. Throws InstabilityError (the last
  // good state written) or OutputError.
  int advance();
  // To the end of the scene's duration with the progress line: 0, or the stopping signal.
  int run();
  bool at_end() const { return sim_.system->step_count() >= sim_.n_steps; }
  // Closes the history after a signal (the checkpoint is written), printing how to continue.
  void stop(int signal);
  // Closes the history, computes the statistics, writes summary.json and prints the timing.
  RunReport finish();

  const Scene& scene() const { return scene_; }
  Simulation& simulation() { return sim_; }
  const Simulation& simulation() const { return sim_; }
  RunOutput& output() { return *out_; }
  double wall() const;

 private:
  [[noreturn]] void output_failure(const std::string& what);
  template <class F>
  auto guarded(F&& f) -> decltype(f());

  std::chrono::steady_clock::time_point t0_;
  CommonOptions options_;
  Scene scene_;
  Simulation sim_;
  std::int64_t first_step_ = 0;
  double wall_before_ = 0.0;
  std::filesystem::path checkpoint_file_;
  std::unique_ptr<RunOutput> out_;
  std::unique_ptr<RunLoop> loop_;
};

}  // namespace brash::app
