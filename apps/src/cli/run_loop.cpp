#include "brash/app/cli/run_loop.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <sstream>

#include "brash/app/cli/progress.h"
#include "brash/app/errors.h"

namespace brash::app {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The first particle whose state is not finite, or −1.
dem::ParticleId non_finite_particle(const dem::ParticleStore& P) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.x[i].allFinite() || !P.v[i].allFinite() || !P.w[i].allFinite()) return P.id[i];
  }
  return -1;
}

}  // namespace

void RunLoop::install_signal_handlers() {
  g_signal.store(0);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

RunLoop::RunLoop(Simulation& sim, RunOutput& out, RunLoopSettings settings, dem::StateArchive* restart)
    : sim_(sim), out_(out), settings_(std::move(settings)) {
  const dem::EnergyReport e0 = sim_.system->energy();
  energy_in0_ = e0.kinetic + e0.rotational + std::abs(e0.elastic);
  potential0_ = e0.potential;
  if (restart) archive_state(*restart);
  rebuilds_ = sim_.system->n_rebuilds();
  impact_speed0_ = sim_.impact_speed;
  last_good_id_ = settings_.identity;
  snapshot(last_good_, last_good_id_);
  last_snapshot_ = last_checkpoint_ = std::chrono::steady_clock::now();
}

double RunLoop::wall() const { return settings_.wall_before + seconds_since(settings_.start); }

void RunLoop::archive_state(dem::StateArchive& ar) {
  ar.value("output/energy_in0", energy_in0_);
  ar.value("output/potential0", potential0_);
}

// Not finite, or energy created out of nothing (the balance, the structure's energy counted in)
// beyond half of all the energy that was there at the start, entered, left or changed form since.
std::optional<std::string> RunLoop::state_problem(const dem::EnergyReport& e) const {
  const double energies[8] = {e.kinetic,    e.rotational, e.elastic,    e.potential,
                              e.dissipated, e.residual,   e.water_work, e.external_work};
  bool finite = true;
  for (double v : energies) finite = finite && std::isfinite(v);
  const dem::ParticleId bad = non_finite_particle(sim_.system->particles());
  if (!finite || bad >= 0) {
    std::ostringstream os;
    if (bad >= 0)
      os << "particle " << bad << " has a non-finite position or velocity";
    else
      os << "the energy is not finite";
    return os.str();
  }
  const CoupledStructure* cs = sim_.structure.get();
  const double created = e.residual + (cs ? cs->model->energy() : 0.0);
  const double budget = energy_in0_ + std::abs(e.water_work) + std::abs(e.external_work) +
                        std::abs(e.dissipated) + std::abs(e.potential - potential0_) + std::abs(e.elastic);
  if (created > 0.5 * budget + 1e-9) {
    std::ostringstream os;
    os << "the energy balance has run away: " << created << " J created against " << budget
       << " J present, entered or converted (kinetic, rotational, elastic, potential change, water and "
          "pusher work, dissipated); lower run.dt or run.dt_safety";
    return os.str();
  }
  return std::nullopt;
}

// After a neighbour rebuild: the critical step re-estimated on the new list (warm-started power
// iteration) against the run's dt.
std::optional<std::string> RunLoop::time_step_problem() {
  dem::DemSystem& sys = *sim_.system;
  if (sys.n_rebuilds() == rebuilds_) return std::nullopt;
  rebuilds_ = sys.n_rebuilds();
  const double v_imp = sim_.impact_speed_auto
                           ? std::max(impact_speed0_, default_impact_speed(sys.max_speed()))
                           : impact_speed0_;
  const dem::TimeStepEstimate est = sys.estimate_time_step(v_imp, 10);
  if (sim_.dt > 1.1 * est.dt_crit && !sim_.force_dt) {
    std::ostringstream os;
    os << "dt = " << sim_.dt << " s exceeds the current critical step " << est.dt_crit
       << " s by more than 10 % (impact speed " << v_imp << " m/s); lower run.dt or run.dt_safety";
    return os.str();
  }
  return std::nullopt;
}

void RunLoop::snapshot(MemoryArchive& a, RunIdentity& at) {
  a.clear();
  a.set_loading(false);
  sim_.archive_state(a);
  out_.archive_state(a);
  archive_state(a);
  at = settings_.identity;
  at.time = sim_.system->time();
  at.step = sim_.system->step_count();
  at.wall_time = wall();
}

void RunLoop::checkpoint_now() {
  MemoryArchive now;
  RunIdentity at;
  snapshot(now, at);
  out_.flush();
  write_checkpoint(settings_.checkpoint_file, at, now);
  last_good_ = std::move(now);
  last_good_id_ = at;
  last_checkpoint_ = last_snapshot_ = std::chrono::steady_clock::now();
}

void RunLoop::fail(const std::string& what) {
  const dem::DemSystem& sys = *sim_.system;
  out_.flush();
  std::ostringstream os;
  os << "unstable at t = " << sys.time() << " s, step " << sys.step_count() << ": " << what;
  try {
    write_checkpoint(settings_.checkpoint_file, last_good_id_, last_good_);
    os << "; the last good state (t = " << last_good_id_.time << " s) is in "
       << settings_.checkpoint_file.string();
  } catch (const std::exception& e) {
    os << "; no checkpoint written (" << e.what() << ")";
  }
  throw InstabilityError(os.str());
}

int RunLoop::advance() {
  dem::DemSystem& sys = *sim_.system;
  const CoupledStructure* cs = sim_.structure.get();
  sim_.step();
  const std::int64_t s = sys.step_count();
  if (cs && cs->contacts->behind_skin() >= 0) {
    std::ostringstream os;
    os << "particle " << cs->contacts->behind_skin()
       << " is behind the structure's skin (it went through the "
       << "structure); lower run.dt or structure.substeps";
    fail(os.str());
  }
  if (const std::optional<std::string> bad = time_step_problem()) fail(*bad);
  if (s % sim_.history_every == 0) {
    const dem::EnergyReport e = sys.energy();
    if (const std::optional<std::string> bad = state_problem(e)) fail(*bad);
    out_.sample(e);
    if (seconds_since(last_snapshot_) >= 2.0) {
      snapshot(last_good_, last_good_id_);
      last_snapshot_ = std::chrono::steady_clock::now();
    }
  }
  if (out_.frame_due(s)) out_.write_frame();
  if (s == settings_.interrupt_at_step) g_signal.store(SIGINT);
  if (const int sig = g_signal.load()) {
    checkpoint_now();
    return sig;
  }
  if (settings_.checkpoint_interval > 0.0 && seconds_since(last_checkpoint_) >= settings_.checkpoint_interval)
    checkpoint_now();
  if (sim_.calibration && sim_.calibration->done()) {
    std::cerr << "brash: the specimen failed at t = " << sys.time() << " s; calibration test complete\n";
    return -1;
  }
  return 0;
}

int RunLoop::run() {
  dem::DemSystem& sys = *sim_.system;
  Progress progress(sim_.n_steps * sim_.dt, sim_.n_steps, sys.step_count());
  while (sys.step_count() < sim_.n_steps) {
    const int r = advance();
    progress.update(sys.time(), sys.step_count());
    if (r > 0) {
      progress.finish();
      return r;
    }
    if (r < 0) break;
  }
  progress.update(sys.time(), sys.step_count(), true);
  progress.finish();
  return 0;
}

}  // namespace brash::app
