#pragma once
// Shared measurement of the DEM benchmarks: a warm-up, then DemSystem::step for the benchmark's
// iterations, reporting wall-clock particle-steps per second (CPU time of the main thread would hide
// the OpenMP workers) and the particle count.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>

#include "brash/dem/dem_system.h"

namespace brash::bench {

inline void measure_steps(benchmark::State& state, dem::DemSystem& sys) {
  for (int s = 0; s < 20; ++s) sys.step();  // warm up: first rebuild, caches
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

}  // namespace brash::bench
