// `brash check`: validate the scene and print what a run would do before anything long starts.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"
#include "brash/app/setup/simulation.h"
#include "brash/app/setup/structure_builder.h"
#include "brash/coupling/coupled_stepper.h"
#include "brash/dem/contact_law_registry.h"
#include "brash/dem/restitution_probe.h"

namespace brash::app {

namespace {

// The structure: counts, frequencies and the damping ratio of each mode (`modes`: none for the
// rigid model).
void print_structure(const Scene& scene, const BuiltStructure& sm, const std::optional<ModalResult>& modes) {
  const fem::ShellModel& m = *sm.model;
  std::printf(
      "structure:\n  model %s, %zu nodes, %zu triangles, %d DOF (%d free), moments about z = %.6g m\n",
      to_string(scene.structure.model), m.mesh().nodes.size(), m.mesh().triangles.size(), m.n_dof(),
      m.n_free(), sm.base_z);
  const double dd =
      scene.structure.thickness / (scene.structure.cylinder ? scene.structure.cylinder_diameter : 1.0);
  if (scene.structure.cylinder && dd > 0.1) {
    std::printf("  warning: thickness/diameter = %.3g > 1/10: thin-shell (Kirchhoff) theory loses accuracy\n",
                dd);
  }
  if (modes) {
    const ModalResult& r = *modes;
    std::printf("  %6s %16s %12s\n", "mode", "frequency (Hz)", "damping");
    for (int k = 0; k < r.frequency.size(); ++k)
      std::printf("  %6d %16.8g %12.6g\n", k + 1, r.frequency(k), r.damping_ratio(k));
  }
}

void print_counts(const Scene& scene, const Simulation& sim) {
  std::printf(
      "counts:\n  particles %zu\n  walls %zu\n  bonds %zu\n  materials %zu\n  neighbour pairs %zu (skin %.4g m)\n",
      sim.system->particles().size(), scene.walls.size(), sim.system->bonds().size(), scene.materials.size(),
      sim.system->neighbor_list().n_pairs(), sim.system->skin());
  if (const auto& rb = sim.system->bodies(); !rb.empty()) {
    std::size_t spheres = 0;
    double m_min = rb.front().mass, m_max = m_min;
    for (const dem::RigidBody& b : rb) {
      spheres += b.members.size();
      m_min = std::min(m_min, b.mass);
      m_max = std::max(m_max, b.mass);
    }
    std::printf("  rigid bodies %zu (floes = \"rigid\"): %zu spheres, masses %.4g–%.4g kg\n", rb.size(),
                spheres, m_min, m_max);
  }
  for (std::size_t b = 0; b < sim.bodies.size(); ++b) {
    const Simulation::BodyReport& r = sim.bodies[b];
    if (r.kind == IceKind::spheres) {
      std::printf("  ice.%zu: %lld listed spheres\n", b, (long long)r.spheres);
      continue;
    }
    std::printf(
        "  ice.%zu: %s, %lld %sfloes, %lld spheres (R = %.4g m, bottom at z = %.4g m), %lld bonds; ice area fraction "
        "%.4f (lattice cells), %.4f (floe polygons)%s\n",
        b, to_string(r.kind), (long long)r.floes, scene.ice[b].rigid_floes ? "rigid " : "",
        (long long)r.spheres, r.radius, r.z_bottom, (long long)r.bonds, r.ice_fraction, r.polygon_fraction,
        scene.ice[b].recycle ? "; recycled (one strip of new ice waits upstream)" : "");
  }
}

void print_time_step(const Scene& scene, const Simulation& sim) {
  const dem::TimeStepEstimate& e = sim.estimate;
  std::printf("time step (docs/design/PHYSICS.md §1.4):\n");
  std::printf("  impact speed      %.6g m/s (%s)\n", sim.impact_speed,
              sim.impact_speed_auto ? "auto: 2 × largest speed, ≥ 0.1" : "run.impact_speed");
  std::printf(
      "  omega_max         %.6g rad/s (power iteration %.6g rad/s after %d iterations, +10 %%; pair bound %.6g rad/s; %ld springs)\n",
      e.omega_max, e.omega_power, e.power_iterations, e.omega_pair, e.n_springs);
  if (!sim.system->bodies().empty())
    std::printf(
        "  rigid floes       %ld contacts at the bodies' effective masses 1/M + (r×n)·I⁻¹·(r×n) (pair bound, +10 %%; "
        "docs/physics-choices.md)\n",
        e.n_body_springs);
  std::printf("  damping ratio     %.6g\n", e.zeta);
  std::printf("  dt_crit           %.6g s\n", e.dt_crit);
  std::printf("  contact time t_c  %.6g s\n", e.contact_time);
  std::printf("  Rayleigh step     %.6g s\n", e.rayleigh);
  std::printf("  auto dt           %.6g s = min(%.3g × dt_crit, t_c/20)\n", sim.dt_auto, scene.run.dt_safety);
  std::printf("  chosen dt         %.6g s (%s; %.4g × dt_crit, t_c/%.4g)%s\n", sim.dt,
              scene.run.dt ? "run.dt" : "auto", sim.dt / e.dt_crit, e.contact_time / sim.dt,
              sim.dt > e.dt_crit ? "  ABOVE dt_crit (forced)" : "");
  if (sim.structure) {
    const CoupledStructure& cs = *sim.structure;
    if (cs.modal_coupling_limit)
      std::printf(
          "  coupling limit    %.6g s = min(√(m_modal/k_c)·(√(1+ζ²) − ζ), π√(m_p/k_c)/%d), m_modal = 1/Σφ² "
          "(docs/physics-choices.md §32)\n",
          cs.coupling_limit, coupling::kModalStepsPerContact);
    else
      std::printf(
          "  coupling limit    %.6g s = √(m_node/k_c)·(√(1+ζ²) − ζ) (docs/design/PHYSICS.md §3, docs/physics-choices.md §30)\n",
          cs.coupling_limit);
    std::printf(
        "  substeps          %d DEM steps per structure step (requested %d%s); structure step %.6g s\n",
        cs.substeps, cs.substeps_requested,
        cs.substeps < cs.substeps_requested ? ", lowered to the limit" : "", cs.substeps * sim.dt);
  }
  std::printf("  steps             %lld for %.6g s; a history sample every %lld steps (%.6g s)\n",
              (long long)sim.n_steps, scene.run.duration, (long long)sim.history_every,
              sim.history_every * sim.dt);
}

// Restitution realized at the chosen dt, per material pair in use, by one impact at the impact
// speed through the stepping code path.
void print_restitution(const Scene& scene, const Simulation& sim) {
  std::map<int, std::pair<double, int>> radius_sum;  // material → (Σ radius, count)
  {
    const dem::ParticleStore& P = sim.system->particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      radius_sum[P.material[i]].first += P.radius[i];
      radius_sum[P.material[i]].second += 1;
    }
  }
  std::set<int> wall_mats;
  for (const WallSpec& w : scene.walls) wall_mats.insert(w.material);
  std::printf("restitution at the chosen dt (head-on impact at %.4g m/s; law %s, force clipped at zero):\n",
              sim.impact_speed, std::string(dem::law_keyword(scene.contact.law)).c_str());
  std::printf("  %-24s %8s %10s %9s %12s\n", "pair", "target", "realized", "error", "steps/contact");
  auto report = [&](int a, int b, bool wall) {
    const double r = radius_sum[a].first / radius_sum[a].second;
    const dem::ImpactProbe p = dem::probe_impact(scene.materials, scene.contact, scene.pairs, a, b, wall, r,
                                                 sim.impact_speed, sim.dt);
    const double target = sim.system->pair_table()(a, b).restitution;
    const std::string name = scene.materials[a].name + (wall ? " – wall " : " – ") + scene.materials[b].name;
    std::printf("  %-24s %8.4f %10.4f %8.2f%% %12ld\n", name.c_str(), target, p.restitution,
                100.0 * (p.restitution - target) / target, p.steps_in_contact);
  };
  for (auto& [a, ra] : radius_sum)
    for (auto& [b, rb] : radius_sum)
      if (b >= a) report(a, b, false);
  for (auto& [a, ra] : radius_sum)
    for (int w : wall_mats) report(a, w, true);
}

// Memory and a run-time estimate from a few measured steps.
void print_memory_and_estimate(const Scene& scene, Simulation& sim) {
  const double n = double(sim.system->particles().size());
  const double pairs = double(sim.system->neighbor_list().n_pairs());
  // Bytes per particle and per neighbour pair of DemSystem's arrays (docs/performance.md).
  const double per_particle = 289.0 + 49.0 * double(scene.walls.size());
  // Per pair: indices, tangential spring, flag, cross slot, adjacency (41 B), +24 B with rolling
  // resistance, and 48 B for each pair whose particles lie in different blocks.
  const double cross = pairs > 0.0 ? double(sim.system->n_cross_pairs()) / pairs : 0.0;
  const double per_pair = 41.0 + 48.0 * cross + (scene.contact.rolling_friction > 0.0 ? 24.0 : 0.0);
  // Per bond: the bond, its forces and dashpots, two indices, its pair slot, face and failure flags, two
  // adjacency entries.
  const double per_bond = double(sizeof(dem::Bond) + sizeof(dem::BondForces) + sizeof(dem::BondDampers) +
                                 3 * sizeof(int) + 2 + 2 * sizeof(int));
  const double bonds = double(sim.system->bonds().size());
  const double bytes = n * per_particle + pairs * per_pair + bonds * per_bond;
  std::printf(
      "memory: about %.3g MB for the DEM state (%.0f B per particle, %.0f B per neighbour pair, %.0f B per bond), "
      "twice that with the last-good-state snapshot a run keeps for checkpoints\n",
      bytes / 1e6, per_particle, per_pair, per_bond);
  // A few coupled steps (DEM, structure contacts, and every `substeps` a structure step).
  const int substeps = sim.structure ? sim.structure->substeps : 1;
  const int probe_steps = int(std::min<std::int64_t>(sim.n_steps, std::max(20, 3 * substeps)));
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < probe_steps; ++s) sim.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double per_step = probe_steps > 0 ? wall / probe_steps : 0.0;
  std::printf(
      "run-time estimate: %lld steps × %.3g s/step (measured over %d steps, %d threads) ≈ %.3g s (%.3g particle-steps/s)\n",
      (long long)sim.n_steps, per_step, probe_steps, omp_get_max_threads(), per_step * double(sim.n_steps),
      per_step > 0.0 ? n / per_step : 0.0);
}

}  // namespace

int check_command(const CommonOptions& options) {
  // 1. Scene.
  Scene scene = read_scene(options.scene, options.overrides);
  if (options.output_dir) scene.output.dir = *options.output_dir;
  const int threads = options.threads >= 0 ? options.threads : scene.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  std::printf("# brash %s check of %s\n# resolved scene (every default filled in):\n%s\n\n", kVersion,
              scene.file.string().c_str(), scene.resolved_toml.c_str());
  if (!scene.unused_keys.empty()) {
    std::printf("unused keys (they do not apply to this scene):\n");
    for (const std::string& k : scene.unused_keys) std::printf("  %s\n", k.c_str());
  }
  // 2. A structure-only scene (for `brash modal`): the structure and its modes.
  if (scene.ice.empty()) {
    if (scene.structure.present) {
      const BuiltStructure sm = assemble_structure(scene);
      std::optional<ModalResult> modes;
      if (scene.structure.model != StructureKind::rigid) modes = structure_modes(scene, *sm.model);
      print_structure(scene, sm, modes);
    }
    std::printf("no particles: a structure-only scene (for `brash modal`)\ncheck: ok\n");
    return 0;
  }
  // 3. The system as a run builds it (the structure's modes solved once, there), its time steps,
  //    the restitution realized, memory and a run-time estimate.
  Simulation sim = prepare_simulation(scene, options.force_dt);
  if (sim.structure) print_structure(scene, sim.structure->built, sim.structure->modes);
  print_counts(scene, sim);
  print_time_step(scene, sim);
  print_restitution(scene, sim);
  print_memory_and_estimate(scene, sim);
  std::printf("check: ok\n");
  return 0;
}

}  // namespace brash::app
