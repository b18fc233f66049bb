#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "errors.h"

namespace brash::app {

double default_impact_speed(double max_speed) { return std::max(0.1, 2.0 * max_speed); }

Simulation prepare_simulation(const Scene& scene, bool force_dt_flag) {
  Simulation sim;
  const std::string file = scene.file.string();
  if (!(scene.run.duration > 0.0)) throw InputError(file + ": run.duration: missing; expected a number > 0 (s)");
  if (scene.n_particles() == 0) throw InputError(file + ": [[ice]]: the scene has no particles");
  if (scene.water.present) {
    throw InputError(file + ": [water]: buoyancy and drag on particles are not available in this version of brash "
                            "(`brash modal` uses the table for the structure's added mass); remove it to run");
  }

  // 1. The DEM system: materials, contact law, gravity, neighbour skin.
  dem::DemSettings settings;
  settings.contact = scene.contact;
  settings.gravity = dem::Vec3(0.0, 0.0, -scene.run.gravity);
  settings.skin = scene.run.neighbor_skin.value_or(0.0);
  sim.system = std::make_unique<dem::DemSystem>(scene.materials, settings, scene.pairs);

  // 2. Particles in scene order, walls.
  dem::ParticleId next_id = 0;
  for (const IceSpec& body : scene.ice) {
    const dem::Material& mat = scene.materials[body.material];
    for (const SphereSpec& s : body.spheres) {
      dem::SphereInit init;
      init.id = next_id++;
      init.position = s.position;
      init.velocity = s.velocity;
      init.angular_velocity = s.angular_velocity;
      init.radius = s.radius;
      init.mass = mat.density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
      init.inertia = 0.4 * init.mass * s.radius * s.radius;  // free sphere: 2/5·m·R²
      init.material = body.material;
      init.fixed = s.fixed;
      for (std::size_t w = 0; w < scene.walls.size(); ++w) {
        const double d = (s.position - scene.walls[w].point).dot(scene.walls[w].normal);
        if (d < s.radius * (1.0 - 1e-9)) {
          std::ostringstream os;
          os << s.where << ": the sphere (radius " << s.radius << " m) overlaps wall." << w
             << " (centre at distance " << d << " m from its plane); place it at least one radius away";
          throw InputError(os.str());
        }
      }
      sim.system->add_sphere(init);
    }
  }
  for (const WallSpec& w : scene.walls) sim.system->add_wall(dem::Wall{w.point, w.normal, w.material});
  // 2b. The structure's contact surface, before the first forces.
  if (scene.structure.present) {
    sim.structure = std::make_unique<CoupledStructure>();
    CoupledStructure& cs = *sim.structure;
    cs.built = build_structure(scene);
    const fem::ShellModel& m = *cs.built.model;
    std::vector<double> half(m.mesh().triangles.size());
    for (std::size_t t = 0; t < half.size(); ++t) half[t] = 0.5 * m.thickness(int(t));
    cs.surface = std::make_unique<coupling::StructureSurface>(m.mesh(), half, scene.structure.two_sided);
    cs.contacts = std::make_unique<coupling::StructureContacts>(*cs.surface, sim.system->pair_table(), scene.contact,
                                                               scene.structure.material, dem::Vec3(0, 0, cs.built.base_z));
    sim.system->set_external_contacts(cs.contacts.get());
    for (const auto& [name, point] : scene.structure.monitor) {
      int best = 0;
      for (int n = 1; n < int(m.mesh().nodes.size()); ++n)
        if ((m.mesh().nodes[n] - point).norm() < (m.mesh().nodes[best] - point).norm()) best = n;
      cs.monitor_names.push_back(name);
      cs.monitor_nodes.push_back(best);
    }
  }
  try {
    sim.system->initialize();
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.file.string() + ": " + e.what());
  }

  // 3. Time step.
  sim.impact_speed_auto = !scene.run.impact_speed.has_value();
  sim.impact_speed = scene.run.impact_speed.value_or(default_impact_speed(sim.system->max_speed()));
  sim.estimate = sim.system->estimate_time_step(sim.impact_speed, 50);
  sim.dt_auto = std::min(scene.run.dt_safety * sim.estimate.dt_crit, sim.estimate.contact_time / 20.0);
  sim.force_dt = scene.run.force_dt || force_dt_flag;
  sim.dt = scene.run.dt.value_or(sim.dt_auto);
  if (scene.run.dt && *scene.run.dt > sim.estimate.dt_crit && !sim.force_dt) {
    std::ostringstream os;
    os.precision(4);
    os << scene.file.string() << ": run.dt: " << *scene.run.dt << " s exceeds the critical time step dt_crit = "
       << sim.estimate.dt_crit << " s (ω_max = " << sim.estimate.omega_max << " rad/s, ζ = " << sim.estimate.zeta
       << ", impact speed " << sim.impact_speed << " m/s); lower run.dt, use dt = \"auto\", or force it with "
       << "run.force_dt = true or --force-dt";
    throw InputError(os.str());
  }
  sim.system->set_dt(sim.dt);
  sim.n_steps = std::max<std::int64_t>(1, std::llround(scene.run.duration / sim.dt));
  // 4. The structure model and the coupling step (PHYSICS.md §3): substeps lowered to the coupling
  //    limit Δt_s ≤ √(m_node/k_c); a DEM step above the limit is refused.
  if (sim.structure) {
    CoupledStructure& cs = *sim.structure;
    const fem::ShellModel& m = *cs.built.model;
    const StructureSpec& st = scene.structure;
    cs.coupling_limit = coupling::coupling_step_limit(m.lumped_nodal_mass(), sim.system->particles(),
                                                      sim.system->pair_table(), scene.contact, st.material,
                                                      sim.impact_speed);
    cs.substeps_requested = st.substeps;
    cs.substeps = st.substeps;
    if (st.model != "rigid") {
      if (sim.dt > cs.coupling_limit) {
        std::ostringstream os;
        os << st.where << ": structure.substeps: even one DEM step (" << sim.dt << " s) exceeds the coupling limit "
           << cs.coupling_limit << " s = √(m_node/k_c); lower run.dt or use model = \"rigid\"";
        throw InputError(os.str());
      }
      cs.substeps = std::max(1, std::min(st.substeps, int(std::floor(cs.coupling_limit / sim.dt))));
    }
    const double dts = cs.substeps * sim.dt;
    const int n_nodes = int(m.mesh().nodes.size());
    if (st.model == "rigid") {
      cs.model = coupling::make_rigid_structure(n_nodes);
    } else {
      const ModalResult modes = structure_modes(scene, m);
      cs.frequencies.assign(modes.frequency.data(), modes.frequency.data() + modes.frequency.size());
      cs.rayleigh = modes.rayleigh;
      try {
        if (st.model == "modal") {
          cs.model = coupling::make_modal_structure(m, modes.modes, modes.damping_ratio, dts, st.static_correction);
        } else {
          const coupling::Integrator integ = st.integrator == "hht" ? coupling::Integrator::hht
                                             : st.integrator == "central" ? coupling::Integrator::central
                                                                          : coupling::Integrator::newmark;
          cs.model = coupling::make_shell_structure(m, modes.rayleigh, dts, integ, st.hht_alpha);
        }
      } catch (const std::invalid_argument& e) {
        throw InputError(st.where + ": structure.integrator: " + e.what());
      }
    }
    cs.stepper = std::make_unique<coupling::CoupledStepper>(*sim.system, *cs.surface, *cs.contacts, *cs.model, cs.substeps);
  }
  sim.history_every = std::max<std::int64_t>(1, std::llround(scene.output.history_interval / sim.dt));
  return sim;
}

}  // namespace brash::app

namespace brash::app {

void Simulation::step() {
  if (structure) {
    structure->stepper->step();
  } else {
    system->step();
  }
}

}  // namespace brash::app
