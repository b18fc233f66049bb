// From a scene to a ready simulation, in the order a run needs (docs/design/ARCHITECTURE.md "The
// flow of one coupled step"): the DEM system, the structure's mesh (generated ice keeps clear of
// it), the bodies, the structure's surface and contacts, the time step, the structure model and
// the coupled stepper.
#include "brash/app/setup/simulation.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "brash/app/errors.h"

namespace brash::app {

double default_impact_speed(double max_speed) { return std::max(0.1, 2.0 * max_speed); }

namespace {

// 1. The DEM system: materials, contact law, gravity, neighbour skin, water.
std::unique_ptr<dem::DemSystem> build_dem(const Scene& scene) {
  dem::DemSettings settings;
  settings.contact = scene.contact;
  settings.gravity = dem::Vec3(0.0, 0.0, -scene.run.gravity);
  settings.skin = scene.run.neighbor_skin.value_or(0.0);
  if (scene.water.present) {
    settings.water = scene.water.settings;
    settings.water.enabled = true;
    settings.water.gravity = scene.run.gravity;
  }
  for (int a = 0; a < 2; ++a) {
    if (!scene.domain.periodic[std::size_t(a)]) continue;
    const std::array<double, 2>& range = a == 0 ? scene.domain.x : scene.domain.y;
    settings.periodic.on[std::size_t(a)] = true;
    settings.periodic.lo[a] = range[0];
    settings.periodic.hi[a] = range[1];
  }
  return std::make_unique<dem::DemSystem>(scene.materials, settings, scene.pairs);
}

// 2. The structure's assembled shell, and the space it takes for the ice generators.
Obstacles build_structure(const Scene& scene, Simulation& sim) {
  Obstacles obstacles;
  obstacles.walls = scene.walls;
  if (!scene.structure.present) return obstacles;
  sim.structure = std::make_unique<CoupledStructure>();
  sim.structure->kind = scene.structure.model;
  sim.structure->built = assemble_structure(scene);
  const fem::ShellModel& m = *sim.structure->built.model;
  double t_max = 0.0;
  for (std::size_t t = 0; t < m.mesh().triangles.size(); ++t) t_max = std::max(t_max, m.thickness(int(t)));
  obstacles.cylinder = true;
  obstacles.half_thickness = 0.5 * t_max;
  obstacles.z_lo = 1e300;
  obstacles.z_hi = -1e300;
  for (const fem::Vec3& p : m.mesh().nodes) {
    obstacles.radius = std::max(obstacles.radius, std::hypot(p.x(), p.y()) + 0.5 * t_max);
    obstacles.z_lo = std::min(obstacles.z_lo, p.z() - 0.5 * t_max);
    obstacles.z_hi = std::max(obstacles.z_hi, p.z() + 0.5 * t_max);
  }
  // Periodic faces: the structure stays inside the box, clear of each face by the largest floe
  // (a rigid floe wraps by its centre, so its spheres may lie that far past a face).
  double reach = 0.0;
  for (const IceSpec& b : scene.ice) reach = std::max(reach, b.kind == IceKind::broken ? b.floe_max : 0.0);
  for (int a = 0; a < 2; ++a) {
    if (!scene.domain.periodic[std::size_t(a)]) continue;
    const std::array<double, 2>& range = a == 0 ? scene.domain.x : scene.domain.y;
    if (-obstacles.radius - reach < range[0] || obstacles.radius + reach > range[1]) {
      std::ostringstream os;
      os << scene.file.string() << ": domain." << (a == 0 ? "x" : "y") << " = [" << range[0] << ", "
         << range[1] << "]: the structure (radius " << obstacles.radius
         << " m about the z axis) must lie inside the box, " << reach
         << " m (the largest floe) clear of each periodic face";
      throw InputError(os.str());
    }
  }
  return obstacles;
}

// 3a. A generated body (level sheet, floe field): its lattice, bonds, recycler, calibration probe.
void place_generated_body(const Scene& scene, std::size_t bi, const Obstacles& obstacles, Simulation& sim) {
  const IceSpec& body = scene.ice[bi];
  dem::ParticleId& next_id = sim.ids.next_id;
  const int bp = sim.system->add_bond_params(body.bonds);
  const dem::Region2 region{body.region_x[0], body.region_x[1], body.region_y[0], body.region_y[1]};
  const std::uint64_t seed = std::uint64_t(scene.run.seed) * 1000003ull + bi;
  GeneratedBody g = generate_body(scene, body, region, seed, obstacles, next_id, sim.ids.next_floe, bp);
  if (g.lattice.spheres.empty())
    throw InputError(body.where + ": the body's region holds no ice (all of it blocked?)");
  next_id += dem::ParticleId(g.lattice.spheres.size());
  if (scene.calibration.present) {
    sim.calibration = std::make_unique<CalibrationProbe>(
        scene.calibration, body.thickness / (2.0 * body.layers), g.lattice, next_id);
  }
  sim.ids.next_floe += int(g.field.floes.size());
  sim.floe_body.resize(std::size_t(sim.ids.next_floe), int(bi));
  dem::add_lattice_body(*sim.system, g.lattice);
  Simulation::BodyReport rep;
  rep.kind = body.kind;
  rep.spheres = std::int64_t(g.lattice.spheres.size());
  rep.bonds = body.rigid_floes ? 0 : std::int64_t(g.lattice.bonds.size());  // rigid: faces covered only
  rep.floes = std::int64_t(g.field.floes.size());
  rep.ice_fraction = g.field.ice_fraction;
  rep.polygon_fraction = g.field.polygon_fraction;
  rep.radius = body.thickness / (2.0 * body.layers);
  rep.z_bottom = g.z_bottom;
  sim.bodies.push_back(rep);
  if (body.recycle) sim.recyclers.emplace_back(scene, int(bi), obstacles, bp, seed);
}

// 3b. A body of listed spheres; none may overlap the structure's wall or a wall.
void place_listed_spheres(const Scene& scene, const IceSpec& body, const Obstacles& obstacles,
                          Simulation& sim) {
  const dem::Material& mat = scene.materials[body.material];
  Simulation::BodyReport rep;
  rep.kind = body.kind;
  rep.spheres = std::int64_t(body.spheres.size());
  sim.bodies.push_back(rep);
  // floes = "rigid": the block's free spheres are one rigid body, a floe of their own.
  const int floe = body.rigid_floes ? sim.ids.next_floe : -1;
  if (body.rigid_floes) {
    ++sim.ids.next_floe;
    sim.floe_body.push_back(int(sim.bodies.size()) - 1);
  }
  for (const SphereSpec& s : body.spheres) {
    dem::SphereInit init;
    init.id = sim.ids.next_id++;
    init.position = s.position;
    init.velocity = s.velocity;
    init.angular_velocity = s.angular_velocity;
    init.radius = s.radius;
    init.mass = mat.density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    init.inertia = 0.4 * init.mass * s.radius * s.radius;  // free sphere: 2/5·m·R²
    init.material = body.material;
    init.fixed = s.fixed;
    init.floe = s.fixed ? -1 : floe;
    init.rigid = body.rigid_floes && !s.fixed;
    // One inside a hollow pile is allowed: with a one-sided skin the run then stops when it
    // reaches the wall from behind.
    if (obstacles.overlaps_shell(s.position, s.radius)) {
      std::ostringstream os;
      os << s.where << ": the sphere (radius " << s.radius
         << " m) overlaps the structure's wall (mid-surface radius "
         << obstacles.radius - obstacles.half_thickness << " m about the z axis, thickness "
         << 2.0 * obstacles.half_thickness << " m); move it clear";
      throw InputError(os.str());
    }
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

// 3. Particles in scene order (ids 0, 1, …), then the walls.
void place_bodies(const Scene& scene, const Obstacles& obstacles, Simulation& sim) {
  for (std::size_t bi = 0; bi < scene.ice.size(); ++bi) {
    if (scene.ice[bi].generated())
      place_generated_body(scene, bi, obstacles, sim);
    else
      place_listed_spheres(scene, scene.ice[bi], obstacles, sim);
  }
  for (const WallSpec& w : scene.walls) {
    dem::Wall wall{w.point, w.normal, w.material, w.velocity};
    wall.drive_force = w.drive_force;
    wall.mass = w.mass;
    wall.far_length = w.far_length;
    if (wall.driven() && !(wall.velocity.norm() > 0.0))
      throw InputError("wall." + std::to_string(&w - scene.walls.data()) +
                       (wall.far_field()
                            ? ".far_field: expected a non-zero velocity (the far sheet's)"
                            : ".drive_force: expected a non-zero velocity (the driven plate's top speed)"));
    sim.system->add_wall(wall);
  }
}

// 4. The structure's contact surface, contacts, waterline monitor and monitor nodes, before the
//    first forces.
void build_surface(const Scene& scene, double outer_radius, Simulation& sim) {
  CoupledStructure& cs = *sim.structure;
  const fem::ShellModel& m = *cs.built.model;
  std::vector<double> half(m.mesh().triangles.size());
  for (std::size_t t = 0; t < half.size(); ++t) half[t] = 0.5 * m.thickness(int(t));
  cs.surface = std::make_unique<coupling::StructureSurface>(m.mesh(), half, scene.structure.two_sided);
  cs.contacts = std::make_unique<coupling::StructureContacts>(*cs.surface, sim.system->pair_table(),
                                                              scene.contact, scene.structure.material,
                                                              dem::Vec3(0, 0, cs.built.base_z));
  sim.system->set_external_contacts(cs.contacts.get());
  coupling::WaterlineSettings ws = scene.structure.waterline;
  ws.outer_radius = outer_radius;
  cs.outer_radius = outer_radius;
  ws.ice_temperature = scene.materials[std::size_t(scene.ice.front().material)].temperature;
  cs.waterline = std::make_unique<coupling::WaterlineMonitor>(ws);
  for (const auto& [name, point] : scene.structure.monitor) {
    int best = 0;
    for (int n = 1; n < int(m.mesh().nodes.size()); ++n)
      if ((m.mesh().nodes[n] - point).norm() < (m.mesh().nodes[best] - point).norm()) best = n;
    cs.monitor_names.push_back(name);
    cs.monitor_nodes.push_back(best);
  }
}

// 5. The system's first forces; monitored particles must exist, and stay (a recycled body's ice
//    leaves the window); the first recycling pass puts one strip of new ice upstream.
void initialize(const Scene& scene, Simulation& sim) {
  const std::string file = scene.file.string();
  const dem::ParticleId next_id = sim.ids.next_id;
  for (std::int64_t id : scene.output.monitor_particles) {
    if (id < 0 || id >= next_id) {
      throw InputError(file + ": output.monitor_particles: no particle with id " + std::to_string(id) +
                       " (ids run from 0 to " + std::to_string(next_id - 1) + ")");
    }
  }
  try {
    sim.system->initialize();
  } catch (const std::invalid_argument& e) {
    throw InputError(file + ": " + e.what());
  }
  for (std::int64_t id : scene.output.monitor_particles) {
    const int f = sim.system->particles().floe[std::size_t(sim.system->index_of(id))];
    if (f >= 0 && scene.ice[std::size_t(sim.floe_body[std::size_t(f)])].recycle) {
      throw InputError(
          file + ": output.monitor_particles: particle " + std::to_string(id) +
          " belongs to a body with recycle = true and may leave the window; monitor a particle of "
          "another body");
    }
  }
  sim.monitored.assign(scene.output.monitor_particles.begin(), scene.output.monitor_particles.end());
  std::sort(sim.monitored.begin(), sim.monitored.end());
  for (IceRecycler& r : sim.recyclers) r.apply(*sim.system, sim.ids, sim.floe_body);
}

// 6. The time step (docs/design/PHYSICS.md §1.4) and the coupling limit (§3,
//    docs/physics-choices.md §30). A flexible structure needs at least one DEM step per structure
//    step: "auto" keeps dt within it; an explicit dt above it is refused in build_coupling. The
//    modal model without static correction moves a node only through its modes: to an impulse it
//    responds as the node's modal mass 1/Σ_i φ_i², not as the lumped mass (§32). Returns whether
//    the checkpoint's dt was adopted.
bool choose_time_step(const Scene& scene, bool force_dt_flag, std::optional<double> checkpoint_dt,
                      Simulation& sim) {
  sim.impact_speed_auto = !scene.run.impact_speed.has_value();
  sim.impact_speed = scene.run.impact_speed.value_or(default_impact_speed(sim.system->max_speed()));
  sim.estimate = sim.system->estimate_time_step(sim.impact_speed, 50);
  sim.dt_auto = std::min(scene.run.dt_safety * sim.estimate.dt_crit, sim.estimate.contact_time / 20.0);
  sim.force_dt = scene.run.force_dt || force_dt_flag;
  sim.dt = scene.run.dt.value_or(sim.dt_auto);
  if (scene.run.dt && *scene.run.dt > sim.estimate.dt_crit && !sim.force_dt) {
    std::ostringstream os;
    os.precision(4);
    os << scene.file.string() << ": run.dt: " << *scene.run.dt
       << " s exceeds the critical time step dt_crit = " << sim.estimate.dt_crit
       << " s (ω_max = " << sim.estimate.omega_max << " rad/s, ζ = " << sim.estimate.zeta << ", impact speed "
       << sim.impact_speed << " m/s); lower run.dt, use dt = \"auto\", or force it with "
       << "run.force_dt = true or --force-dt";
    throw InputError(os.str());
  }
  if (CoupledStructure* cs = sim.structure.get()) {
    if (cs->kind != StructureKind::rigid) cs->modes = structure_modes(scene, *cs->built.model);
    const bool modal_only = cs->kind == StructureKind::modal && !scene.structure.static_correction;
    cs->modal_coupling_limit = modal_only;
    cs->coupling_limit = coupling::coupling_step_limit(
        modal_only ? coupling::modal_nodal_mass(*cs->built.model, cs->modes->modes)
                   : cs->built.model->lumped_nodal_mass(),
        sim.system->particles(), sim.system->pair_table(), scene.contact, scene.structure.material,
        sim.impact_speed, modal_only ? coupling::kModalStepsPerContact : 0);
    if (cs->kind != StructureKind::rigid && !scene.run.dt && sim.dt > cs->coupling_limit) {
      sim.dt = cs->coupling_limit;
      sim.dt_auto = sim.dt;
    }
  }
  sim.dt_own = sim.dt;
  const bool adopted = checkpoint_dt && *checkpoint_dt != sim.dt &&
                       std::abs(*checkpoint_dt - sim.dt) <= kRestartDtTolerance * sim.dt;
  if (adopted) sim.dt = *checkpoint_dt;
  sim.system->set_dt(sim.dt);
  sim.n_steps = std::max<std::int64_t>(1, std::llround(scene.run.duration / sim.dt));
  return adopted;
}

// The structure model the scene names (docs/design/ARCHITECTURE.md "Extension points").
std::unique_ptr<coupling::StructureModel> make_structure_model(const StructureSpec& st,
                                                               const CoupledStructure& cs, double dts) {
  const fem::ShellModel& m = *cs.built.model;
  switch (cs.kind) {
    case StructureKind::rigid:
      return coupling::make_rigid_structure(int(m.mesh().nodes.size()));
    case StructureKind::modal:
      return coupling::make_modal_structure(m, cs.modes->modes, cs.modes->damping_ratio, dts,
                                            st.static_correction);
    case StructureKind::shell:
      return coupling::make_shell_structure(m, cs.modes->rayleigh, dts, st.integrator, st.hht_alpha);
  }
  throw std::logic_error("unknown structure model");
}

// 7. The structure model and the coupled stepper (docs/design/PHYSICS.md §3): substeps lowered to
//    the coupling limit Δt_s ≤ √(m_node/k_c); a DEM step above the limit is refused.
void build_coupling(const Scene& scene, bool adopted, Simulation& sim) {
  CoupledStructure& cs = *sim.structure;
  const StructureSpec& st = scene.structure;
  cs.substeps_requested = st.substeps;
  cs.substeps = st.substeps;
  if (cs.kind != StructureKind::rigid) {
    // An adopted step may exceed this build's estimate of the limit by the tolerance.
    if (sim.dt > cs.coupling_limit * (adopted ? 1.0 + kRestartDtTolerance : 1.0)) {
      std::ostringstream os;
      os << st.where << ": structure.substeps: even one DEM step (" << sim.dt
         << " s) exceeds the coupling limit " << cs.coupling_limit
         << " s = √(m_node/k_c); lower run.dt or use model = \"rigid\"";
      throw InputError(os.str());
    }
    cs.substeps = std::max(1, int(std::min(double(st.substeps), std::floor(cs.coupling_limit / sim.dt))));
    cs.frequencies.assign(cs.modes->frequency.data(),
                          cs.modes->frequency.data() + cs.modes->frequency.size());
    cs.rayleigh = cs.modes->rayleigh;
  }
  try {
    cs.model = make_structure_model(st, cs, cs.substeps * sim.dt);
  } catch (const std::invalid_argument& e) {
    throw InputError(st.where + ": structure.integrator: " + e.what());
  }
  cs.stepper = std::make_unique<coupling::CoupledStepper>(*sim.system, *cs.surface, *cs.contacts, *cs.model,
                                                          cs.substeps);
}

}  // namespace

Simulation prepare_simulation(const Scene& scene, bool force_dt_flag, std::optional<double> checkpoint_dt) {
  const std::string file = scene.file.string();
  if (!(scene.run.duration > 0.0))
    throw InputError(file + ": run.duration: missing; expected a number > 0 (s)");
  if (scene.ice.empty()) throw InputError(file + ": [[ice]]: the scene has no particles");
  Simulation sim;
  sim.system = build_dem(scene);                                                    // 1
  const Obstacles obstacles = build_structure(scene, sim);                          // 2
  place_bodies(scene, obstacles, sim);                                              // 3
  if (sim.structure) build_surface(scene, obstacles.radius, sim);                   // 4
  initialize(scene, sim);                                                           // 5
  const bool adopted = choose_time_step(scene, force_dt_flag, checkpoint_dt, sim);  // 6
  if (sim.structure) build_coupling(scene, adopted, sim);                           // 7
  sim.history_every = std::max<std::int64_t>(1, std::llround(scene.output.history_interval / sim.dt));
  if (!sim.recyclers.empty()) sim.recycle_every = std::max<std::int64_t>(1, std::llround(0.02 / sim.dt));
  return sim;
}

namespace {
// A cell crushed to its centre against the structure (plastic overlap at kCrushReach·R) is consumed
// once a cell behind it (touching it, within 60° of the skin's normal at its contact) touches the
// skin itself: the follower has crushed through the rest of it, and the crushed ice is extruded
// (docs/failure-laws.md "Crushed-through cells"). It leaves the run with its energy, booked as
// outflow; monitored particles stay. Checked every kExtrudeEvery steps.
constexpr std::int64_t kExtrudeEvery = 10;

std::int64_t extrude_crushed_through(dem::DemSystem& system, coupling::StructureContacts& contacts,
                                     const std::vector<dem::ParticleId>& monitored) {
  const std::vector<coupling::StructureContacts::AtLimit> limit = contacts.at_crushing_limit();
  if (limit.empty()) return 0;
  const dem::ParticleStore& P = system.particles();
  std::vector<std::uint8_t> mark(P.size(), 0);
  std::vector<dem::Vec3> normal(P.size(), dem::Vec3::Zero());
  for (const auto& a : limit) {
    if (std::binary_search(monitored.begin(), monitored.end(), a.id)) continue;
    const auto i = std::size_t(system.index_of(a.id));
    mark[i] = 1;
    normal[i] = (P.x[i] - a.point).normalized();
  }
  std::vector<std::uint8_t> remove(P.size(), 0);
  std::vector<dem::ParticleId> ids;
  for (const auto& [i, j] : system.touching(mark)) {
    if (remove[std::size_t(i)] || !contacts.touching(P.id[std::size_t(j)])) continue;
    const dem::Vec3 d = P.x[std::size_t(j)] - P.x[std::size_t(i)];
    if (d.dot(normal[std::size_t(i)]) > 0.5 * d.norm()) {
      remove[std::size_t(i)] = 1;
      ids.push_back(P.id[std::size_t(i)]);
    }
  }
  if (ids.empty()) return 0;
  system.remove_particles(remove, contacts.release(ids));
  return std::int64_t(ids.size());
}
}  // namespace

void Simulation::step() {
  if (calibration) calibration->drive(*system);
  if (structure) {
    structure->stepper->step();
    structure->waterline->accumulate(structure->contacts->contacts(), system->dt());
    if (system->step_count() % kExtrudeEvery == 0)
      extruded += extrude_crushed_through(*system, *structure->contacts, monitored);
  } else {
    system->step();
  }
  if (recycle_every > 0 && system->step_count() % recycle_every == 0)
    for (IceRecycler& r : recyclers) r.apply(*system, ids, floe_body);
}

void Simulation::archive_state(dem::StateArchive& ar) {
  system->archive_state(ar);
  if (structure) {
    structure->stepper->archive_state(ar);
    structure->waterline->archive_state(ar);
  }
  ar.value("simulation/next_id", ids.next_id);
  ar.value("simulation/next_floe", ids.next_floe);
  ar.value("simulation/extruded", extruded);
  ar.array("simulation/floe_body", floe_body);
  for (std::size_t k = 0; k < recyclers.size(); ++k)
    recyclers[k].archive_state(ar, "recycler/" + std::to_string(k) + "/");
  if (calibration) calibration->archive_state(ar);
}

}  // namespace brash::app
