// Shell FEM costs (issue "Shell FEM", Speed): assembly, factorization and per-step cost of Newmark and
// of modal superposition with 10 modes, on the 1,400-triangle pile cylinder (D = 0.55 m, t = 0.01 m,
// H = 2 m) and a ≈50,000-triangle one, clamped at the base. Counter: structure DOF-steps per second.
#include <benchmark/benchmark.h>

#include "brash/fem/modal_solver.h"
#include "brash/fem/shell_model.h"
#include "brash/fem/transient.h"

using namespace brash::fem;

namespace {

TriangleMesh cylinder(int elements) {
  CylinderMeshSpec s{0.55, 0.01, 2.0, -1.0, elements, 0.0, 0.0};
  return make_cylinder_mesh(s);
}

ShellModel model(const TriangleMesh& mesh) {
  ShellModel m(mesh, 0.01, ShellMaterial{2.1e11, 0.3, 7850.0});
  for (int n : m.mesh().group("base")->nodes) m.fix_all(n);
  return m;
}

Eigen::VectorXd top_load(const ShellModel& m) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.n_dof());
  for (int n : m.mesh().group("top")->nodes) f(6 * n) = 1.0;
  return m.restrict_to_free(f);
}

void Assembly(benchmark::State& state) {
  const TriangleMesh mesh = cylinder(int(state.range(0)));
  for (auto _ : state) {
    ShellModel m = model(mesh);
    m.assemble(MassKind::consistent);
    benchmark::DoNotOptimize(m.stiffness().nonZeros());
  }
  state.counters["triangles"] = double(mesh.triangles.size());
}

void Factorization(benchmark::State& state) {
  ShellModel m = model(cylinder(int(state.range(0))));
  m.assemble(MassKind::consistent);
  const double dt = 1e-4;
  for (auto _ : state) {
    NewmarkIntegrator nm(m.stiffness(), m.mass(), Rayleigh{}, dt);
    benchmark::DoNotOptimize(&nm);
  }
  state.counters["free_dof"] = double(m.n_free());
}

void NewmarkStep(benchmark::State& state) {
  ShellModel m = model(cylinder(int(state.range(0))));
  m.assemble(MassKind::consistent);
  NewmarkIntegrator nm(m.stiffness(), m.mass(), rayleigh_damping(0.02, 50.0, 150.0), 1e-4);
  const Eigen::VectorXd f = top_load(m), zero = Eigen::VectorXd::Zero(m.n_free());
  nm.initialize(zero, zero, zero);
  std::int64_t steps = 0;
  for (auto _ : state) {
    nm.step(f);
    ++steps;
  }
  state.counters["free_dof"] = double(m.n_free());
  state.counters["dof_steps_per_second"] =
      benchmark::Counter(double(m.n_free()) * double(steps), benchmark::Counter::kIsRate);
}

void ModalStep(benchmark::State& state) {
  ShellModel m = model(cylinder(int(state.range(0))));
  m.assemble(MassKind::consistent);
  const Modes modes = lowest_modes(m.stiffness(), m.mass(), 10);
  ModalSuperposition ms(modes, Eigen::VectorXd::Constant(10, 0.02), 1e-4);
  const Eigen::VectorXd f = top_load(m), zero = Eigen::VectorXd::Zero(m.n_free());
  ms.initialize(zero, zero, m.mass(), zero);
  std::int64_t steps = 0;
  for (auto _ : state) {
    ms.step(f);
    benchmark::DoNotOptimize(ms.displacement().data());  // the full-field recovery Φq every step
    ++steps;
  }
  state.counters["free_dof"] = double(m.n_free());
  state.counters["dof_steps_per_second"] =
      benchmark::Counter(double(m.n_free()) * double(steps), benchmark::Counter::kIsRate);
}

void ModalSolve(benchmark::State& state) {
  ShellModel m = model(cylinder(int(state.range(0))));
  m.assemble(MassKind::consistent);
  for (auto _ : state) benchmark::DoNotOptimize(lowest_modes(m.stiffness(), m.mass(), 10).omega2(0));
  state.counters["free_dof"] = double(m.n_free());
}

}  // namespace

BENCHMARK(Assembly)->Arg(1400)->Arg(50000)->Unit(benchmark::kMillisecond);
BENCHMARK(Factorization)->Arg(1400)->Arg(50000)->Unit(benchmark::kMillisecond);
BENCHMARK(NewmarkStep)->Arg(1400)->Arg(50000)->Unit(benchmark::kMicrosecond);
BENCHMARK(ModalSolve)->Arg(1400)->Arg(50000)->Unit(benchmark::kMillisecond);
BENCHMARK(ModalStep)->Arg(1400)->Arg(50000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
