// Cost of the structure contact phase (issue "Coupling", Speed): a layer of ice spheres packed around
// the 1,400-triangle pile cylinder (all of them in contact or within reach), the contact phase alone
// per particle near the structure, and a whole coupled step (DEM + contacts + shell structure step)
// of the same scene. Counters: ns per near particle, contact share of the coupled step.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "brash/coupling/coupled_stepper.h"
#include "brash/coupling/structure_contacts.h"
#include "brash/coupling/structure_model.h"
#include "brash/coupling/structure_surface.h"
#include "brash/fem/mesh.h"
#include "brash/fem/shell_model.h"

using namespace brash;

namespace {

struct Scene {
  std::unique_ptr<dem::DemSystem> sys;
  std::unique_ptr<fem::ShellModel> model;
  std::unique_ptr<coupling::StructureSurface> surface;
  std::unique_ptr<coupling::StructureContacts> contacts;
  std::unique_ptr<coupling::StructureModel> structure;
  std::unique_ptr<coupling::CoupledStepper> stepper;
  int near = 0;
};

// Rings of spheres (R = 0.05 m) just touching the pile's outer skin, 8 rings in z.
Scene make_scene() {
  Scene s;
  dem::Material ice{"ice", 910.0, 1e8, 0.33, 0.3, 0.3, false, -5};
  dem::Material steel{"steel", 7850.0, 2.1e11, 0.3, 0.5, 0.15, false, -5};
  dem::DemSettings ds;
  ds.gravity = dem::Vec3::Zero();
  s.sys = std::make_unique<dem::DemSystem>(std::vector<dem::Material>{ice, steel}, ds);
  const double R = 0.05, rc = 0.275 + R - 1e-4;
  int id = 0;
  for (int k = 0; k < 8; ++k)
    for (int a = 0; a < 20; ++a) {
      const double phi = 2 * M_PI * (a + 0.5 * (k % 2)) / 20;
      dem::SphereInit p;
      p.id = id++;
      p.position = dem::Vec3(rc * std::cos(phi), rc * std::sin(phi), -0.6 + 0.11 * k);
      p.velocity = -0.05 * dem::Vec3(std::cos(phi), std::sin(phi), 0.0);
      p.radius = R;
      p.mass = 910.0 * 4.0 / 3.0 * M_PI * R * R * R;
      p.inertia = 0.4 * p.mass * R * R;
      s.sys->add_sphere(p);
    }
  s.near = id;
  fem::CylinderMeshSpec spec{0.55, 0.01, 2.0, -1.0, 1400, 0.0, 0.0};
  s.model = std::make_unique<fem::ShellModel>(fem::make_cylinder_mesh(spec), 0.01,
                                              fem::ShellMaterial{2.1e11, 0.3, 7850.0});
  for (int n : s.model->mesh().group("base")->nodes) s.model->fix_all(n);
  s.model->assemble(fem::MassKind::consistent);
  s.surface = std::make_unique<coupling::StructureSurface>(
      s.model->mesh(), std::vector<double>(s.model->mesh().triangles.size(), 0.005), false);
  s.contacts = std::make_unique<coupling::StructureContacts>(*s.surface, s.sys->pair_table(),
                                                             dem::ContactSettings{}, 1, dem::Vec3(0, 0, -1));
  s.sys->set_external_contacts(s.contacts.get());
  s.sys->set_dt(5e-5);
  s.sys->initialize();
  s.structure = coupling::make_shell_structure(*s.model, fem::rayleigh_damping(0.02, 70.0, 95.0), 4 * 5e-5,
                                               coupling::Integrator::newmark, 0.0);
  s.stepper = std::make_unique<coupling::CoupledStepper>(*s.sys, *s.surface, *s.contacts, *s.structure, 4);
  return s;
}

void ContactPhase(benchmark::State& state) {
  Scene s = make_scene();
  const auto& P = s.sys->particles();
  std::vector<dem::Vec3> f(P.size(), dem::Vec3::Zero()), t(P.size(), dem::Vec3::Zero());
  for (auto _ : state) s.contacts->add_forces(P, P.v, P.w, f, t, 5e-5);
  state.counters["near_particles"] = s.near;
  state.counters["contacts"] = double(s.contacts->contacts().size());
  state.counters["ns_per_near_particle"] = benchmark::Counter(
      double(s.near) * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void CoupledStep(benchmark::State& state) {
  Scene s = make_scene();
  std::int64_t steps = 0;
  for (auto _ : state) {
    s.stepper->step();
    ++steps;
  }
  state.counters["particles"] = s.near;
}

}  // namespace

BENCHMARK(ContactPhase)->Unit(benchmark::kMicrosecond);
BENCHMARK(CoupledStep)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
