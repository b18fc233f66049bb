// DEM throughput on a bed of touching spheres (issue "Foundation", Speed): two layers on a square
// lattice, d = 0.1 m, ρ = 910, Hertz E = 1 GPa, ν = 0.3, e = 0.3, μ = 0.3, dt = 1e-5 s, random
// velocities up to 0.05 m/s per component, rigid walls under and around the bed, no gravity; stepped
// through DemSystem::step, the code path of `brash run`. Benchmarks Bed/<particles>/<threads> and
// BedSize/<particles>/1 (more sizes, one thread), each timing steps 21–170 of fresh beds
// (bench_support.h, measure_windows). Layer/<particles>/<threads>: the same two layers in a box
// periodic in x and y (domain.periodic), simple cubic, without walls.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <random>

#include "bench_support.h"
#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

std::unique_ptr<DemSystem> make_bed(int n_particles, bool periodic = false) {
  Material ice{"ice", 910.0, 1e9, 0.3, 0.3, 0.3, false, -5};
  Material wall{"wall", 7800.0, 0.0, 0.0, 0.3, 0.3, true, -5};
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 1e-5;
  const double d = 0.1, r = 0.5 * d, m = 910.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const int side = int(std::lround(std::sqrt(n_particles / 2.0)));
  if (periodic) {  // the box: the lattice's period, so the spheres touch across the faces too
    s.periodic.on = {true, true, false};
    s.periodic.lo = Vec3::Zero();
    s.periodic.hi = Vec3(d * side, d * side, 0.0);
  }
  auto sys = std::make_unique<DemSystem>(std::vector<Material>{ice, wall}, s);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  int id = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        SphereInit p;
        p.id = id++;
        p.position = Vec3(r + d * i, r + d * j, r + d * k);
        p.velocity = Vec3(u(rng), u(rng), u(rng));
        p.radius = r;
        p.mass = m;
        p.inertia = 0.4 * m * r * r;
        sys->add_sphere(p);
      }
  const double L = d * side;
  if (!periodic) {
    sys->add_wall(Wall{Vec3::Zero(), Vec3::UnitZ(), 1});
    sys->add_wall(Wall{Vec3::Zero(), Vec3::UnitX(), 1});
    sys->add_wall(Wall{Vec3::Zero(), Vec3::UnitY(), 1});
    sys->add_wall(Wall{Vec3(L, L, 0), -Vec3::UnitX(), 1});
    sys->add_wall(Wall{Vec3(L, L, 0), -Vec3::UnitY(), 1});
  }
  sys->initialize();
  return sys;
}

// Steps timed per bed after the warm-up, the same at every size: the bed's contacts form and break
// as it moves (on the 10⁴ bed 15.8 k contacts after 26 steps, 18.8 k after 132, 15.3 k after
// 1,407), so a cost per particle-step compared across sizes needs the same interval.
constexpr int kWindow = 150;

void run_bed(benchmark::State& state, bool periodic) {
  const int n = int(state.range(0));
  omp_set_num_threads(int(state.range(1)));
  std::unique_ptr<DemSystem> sys;
  brash::bench::measure_windows(
      state,
      [&]() -> DemSystem& {
        sys.reset();  // one bed in memory at a time (10⁶: about 0.7 GB)
        sys = make_bed(n, periodic);
        return *sys;
      },
      kWindow);
  state.counters["contacts"] = double(sys->n_contacts());
  state.counters["rebuilds"] = double(sys->n_rebuilds());
  state.counters["pairs"] = double(sys->neighbor_list().n_pairs());
  state.counters["cross_pairs"] = double(sys->n_cross_pairs());
}

void Bed(benchmark::State& state) { run_bed(state, false); }
void Layer(benchmark::State& state) { run_bed(state, true); }

// The same bed at sizes between 10⁴ and 2·10⁵ on one thread: where the cost per particle-step
// rises as the bed (about 400 B per particle) outgrows the caches (docs/performance.md, "The cost
// per particle-step against the bed's size").
void BedSize(benchmark::State& state) { Bed(state); }

}  // namespace

// Named exactly Bed/<particles>/<threads>.
BENCHMARK(Bed)
    ->Args({10000, 1})
    ->Args({10000, 2})
    ->Args({100000, 1})
    ->Args({100000, 2})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(Layer)
    ->Args({10000, 1})
    ->Args({10000, 2})
    ->Args({100000, 1})
    ->Args({100000, 2})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BedSize)
    ->ArgsProduct({{10000, 20000, 30000, 50000, 100000, 200000}, {1}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
