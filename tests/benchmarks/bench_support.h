#pragma once
// Shared measurement of the DEM benchmarks, reporting wall-clock particle-steps per second (CPU
// time of the main thread would hide the OpenMP workers) and the particle count.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>

#include "brash/dem/dem_system.h"

namespace brash::bench {

constexpr int kWarmUp = 20;  // steps before timing: the first rebuild, caches

// A warm-up, then DemSystem::step for the benchmark's iterations (as many as its minimum time
// asks: a small system is timed over more steps than a large one).
inline void measure_steps(benchmark::State& state, dem::DemSystem& sys) {
  for (int s = 0; s < kWarmUp; ++s) sys.step();
  std::int64_t steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    sys.step();
    ++steps;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double np = double(sys.particles().size());
  state.counters["particle_steps_per_second"] = np * double(steps) / wall;
  state.counters["particles"] = np;
}

// The same window of steps at every size: each iteration makes a fresh system (`make()`, returning
// it; untimed), steps it kWarmUp steps (untimed) and times the next `window` steps. A system whose
// state changes as it runs (a bed's contacts form and break) is then timed over the same physical
// interval at every size; measure_steps times a 10⁴ bed over about ten times the steps of a 10⁵
// one (docs/performance.md, "The same window of steps at every size").
template <class Make>
void measure_windows(benchmark::State& state, Make make, int window) {
  double wall = 0.0, particle_steps = 0.0, np = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    dem::DemSystem& sys = make();
    for (int s = 0; s < kWarmUp; ++s) sys.step();
    np = double(sys.particles().size());
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < window; ++s) sys.step();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    particle_steps += np * double(window);
  }
  state.counters["particle_steps_per_second"] = particle_steps / wall;
  state.counters["particles"] = np;
  state.counters["window"] = double(window);
}

}  // namespace brash::bench
