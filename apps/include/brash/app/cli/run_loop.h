#pragma once
// The stepping of `brash run` and its guards: instability (non-finite state, runaway energy, a
// particle through the structure, dt above the current critical step), signals, and the
// checkpoint policy (a snapshot of the last good state every 2 s of wall time, periodic
// checkpoints, the checkpoint an instability or a signal writes).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "brash/app/output/checkpoint.h"
#include "brash/app/output/run_output.h"
#include "brash/app/setup/simulation.h"

namespace brash::app {

struct RunLoopSettings {
  std::filesystem::path checkpoint_file;
  RunIdentity identity;                         // how the run was started (the checkpoints record it)
  double wall_before = 0.0;                     // s, the earlier parts of a restarted run (NaN: unknown)
  double checkpoint_interval = 0.0;             // s of wall time between periodic checkpoints (0: none)
  std::int64_t interrupt_at_step = -1;          // tests: behave as if SIGINT arrived after this step
  std::chrono::steady_clock::time_point start;  // the process's start, for wall times
};

class RunLoop {
 public:
  // `restart`: the checkpoint's archive, to restore the guards' reference energies.
  RunLoop(Simulation& sim, RunOutput& out, RunLoopSettings settings, dem::StateArchive* restart = nullptr);
  // Steps to the end of the run (or the end of a calibration test). Returns the signal that
  // stopped it after writing a checkpoint (0: it ran to the end). Throws InstabilityError after
  // writing the last good state.
  int run();
  // One step and what follows it (guards, history sample, frame, checkpoint policy): 0 to go on, the
  // signal that stopped it after writing a checkpoint, or −1 when a calibration test is complete.
  int advance();
  // Catches SIGINT and SIGTERM from now on (a signal during set-up stops the run at its first step).
  static void install_signal_handlers();

 private:
  std::optional<std::string> state_problem(const dem::EnergyReport& e) const;
  std::optional<std::string> time_step_problem();
  void snapshot(MemoryArchive& a, RunIdentity& at);
  void checkpoint_now();
  [[noreturn]] void fail(const std::string& what);
  void archive_state(dem::StateArchive& ar);
  double wall() const;

  Simulation& sim_;
  RunOutput& out_;
  RunLoopSettings settings_;
  MemoryArchive last_good_;
  RunIdentity last_good_id_;
  std::chrono::steady_clock::time_point last_snapshot_, last_checkpoint_;
  std::int64_t rebuilds_ = 0;
  double impact_speed0_ = 0.0;
  // For the runaway check: kinetic, rotational and elastic energy at the start, and the potential.
  double energy_in0_ = 0.0, potential0_ = 0.0;
};

}  // namespace brash::app
