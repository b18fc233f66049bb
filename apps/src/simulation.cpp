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
  if (scene.structure.present) {
    throw InputError(scene.structure.where + ": [structure]: coupled runs are not available in this version of brash "
                                             "(`brash modal` and `brash check` use the table); remove it to run");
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
  sim.history_every = std::max<std::int64_t>(1, std::llround(scene.output.history_interval / sim.dt));
  return sim;
}

}  // namespace brash::app
