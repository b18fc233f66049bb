// Throughput of generated ice in water (issue "Ice and water", Speed): a bonded level sheet and a
// broken floe field (70 %, floes 0.5–2 m), both 0.2 m thick in two layers (R = 0.05 m), floating at
// equilibrium in a 0.3 m/s current (buoyancy, form and skin drag), ice E = 1 GPa, bonds with the
// material's E and ν, ζ_b = 0.1, dt = 0.2 × dt_crit of the bonded lattice; stepped through
// DemSystem::step. Benchmarks Sheet/<particles>/<threads> and Field/<particles>/<threads>.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>

#include "bench_support.h"
#include "brash/dem/dem_system.h"
#include "brash/dem/ice_field.h"

using namespace brash::dem;

namespace {

std::unique_ptr<DemSystem> make_ice(int n_particles, bool broken) {
  Material ice{"ice", 910.0, 1e9, 0.33, 0.3, 0.3, false, -5};
  DemSettings s;
  s.gravity = Vec3(0, 0, -9.81);
  s.water.enabled = true;
  s.water.current = Vec3(0.3, 0, 0);
  auto sys = std::make_unique<DemSystem>(std::vector<Material>{ice}, s);
  const double R = 0.05, cell = 0.1, c = broken ? 0.7 : 1.0;
  const double side = std::sqrt(n_particles / 2.0 / c) * cell;
  const Region2 region{0.0, side, 0.0, side};
  FloeField field;
  if (broken) {
    FloeFieldSpec fs;
    fs.region = region;
    fs.cell = cell;
    fs.concentration = c;
    fs.d_min = 0.5;
    fs.d_max = 2.0;
    field = generate_broken_field(fs);
  } else {
    field = generate_level_sheet(region, cell, {});
  }
  BondParams bp;
  bp.youngs_modulus = 1e9;
  bp.shear_modulus = 1e9 / (2 * 1.33);
  LatticeBodySpec ls;
  ls.radius = R;
  ls.layers = 2;
  ls.z_bottom = -910.0 / 1025.0 * 0.2;
  ls.velocity = s.water.current;
  ls.bond_params = sys->add_bond_params(bp);
  const LatticeBody body = build_lattice_body(field, region, ls);
  add_lattice_body(*sys, body);
  sys->initialize();
  sys->set_dt(0.2 * sys->estimate_time_step(0.5).dt_crit);
  return sys;
}

void run(benchmark::State& state, bool broken) {
  omp_set_num_threads(int(state.range(1)));
  auto sys = make_ice(int(state.range(0)), broken);
  brash::bench::measure_steps(state, *sys);
  state.counters["bonds"] = double(sys->bonds().size());
  state.counters["dt"] = sys->dt();
}

void Sheet(benchmark::State& state) { run(state, false); }
void Field(benchmark::State& state) { run(state, true); }

}  // namespace

BENCHMARK(Sheet)->Args({10000, 1})->Args({10000, 2})->Args({100000, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(Field)->Args({10000, 1})->Args({10000, 2})->Args({100000, 2})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
