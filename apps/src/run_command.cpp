// `brash run`: read the scene, build the system, step it, write history.h5 and summary.json.
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "errors.h"
#include "history_writer.h"
#include "progress.h"
#include "simulation.h"
#include "history_statistics.h"
#include "vtk_writer.h"

namespace brash::app {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

void apply_threads(int cli, int scene) {
  const int n = cli >= 0 ? cli : scene;
  if (n > 0) omp_set_num_threads(n);
}

// Series of history.h5 in the order the sampler appends them.
std::vector<HistoryWriter::Series> history_layout(std::size_t k, std::size_t n_monitors, bool structure,
                                                  bool calibration) {
  std::vector<HistoryWriter::Series> s = {
      {"/time", "s", {}},
      {"/energy/kinetic", "J", {}},
      {"/energy/rotational", "J", {}},
      {"/energy/elastic", "J", {}},
      {"/energy/potential", "J", {}},
      {"/energy/dissipated", "J", {}},
      {"/energy/residual", "J", {}},
      {"/energy/water_work", "J", {}},
      {"/energy/external_work", "J", {}},
      {"/bonds/broken", "1", {}},
      {"/bonds/events", "s, m, m, m, 1 (1 tension, 2 shear, 3 compression)", {5}},
  };
  if (k > 0) {
    s.push_back({"/particles/position", "m", {k, 3}});
    s.push_back({"/particles/velocity", "m/s", {k, 3}});
    s.push_back({"/particles/angular_velocity", "rad/s", {k, 3}});
    s.push_back({"/particles/force", "N", {k, 3}});
  }
  if (structure) {
    s.push_back({"/ice_load/force", "N", {3}});
    s.push_back({"/ice_load/moment", "N*m", {3}});
    s.push_back({"/ice_load/force_max", "N", {3}});
    s.push_back({"/energy/structure", "J", {}});
    s.push_back({"/structure/base_reaction", "N (0:3), N*m (3:6)", {6}});
    if (n_monitors > 0) {
      s.push_back({"/structure/displacement", "m", {n_monitors, 3}});
      s.push_back({"/structure/velocity", "m/s", {n_monitors, 3}});
      s.push_back({"/structure/acceleration", "m/s^2", {n_monitors, 3}});
    }
  }
  if (calibration) {  // the last four series (see sample())
    s.push_back({"/calibration/displacement", "m", {}});
    s.push_back({"/calibration/force", "N", {}});
    s.push_back({"/calibration/stress", "Pa", {}});
    s.push_back({"/calibration/strain", "1", {}});
  }
  return s;
}

// The first particle whose state is not finite, or −1.
dem::ParticleId non_finite_particle(const dem::ParticleStore& P) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.x[i].allFinite() || !P.v[i].allFinite() || !P.w[i].allFinite()) return P.id[i];
  }
  return -1;
}

void write_summary(const std::filesystem::path& file, const Scene& scene, const Simulation& sim,
                   std::int64_t steps, double wall, const std::vector<std::string>& statistics,
                   const CalibrationResult* calib) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the summary");
  out.precision(10);
  const double n = double(sim.system->particles().size());
  out << "{\n"
      << "  \"version\": \"" << kVersion << "\",\n"
      << "  \"scene\": \"" << scene.file.filename().string() << "\",\n"
      << "  \"n_particles\": " << sim.system->particles().size() << ",\n"
      << "  \"n_walls\": " << scene.walls.size() << ",\n"
      << "  \"n_bonds\": " << sim.system->bonds().size() << ",\n"
      << "  \"n_bonds_broken\": " << sim.system->n_bonds_broken() << ",\n"
      << "  \"dt\": " << sim.dt << ",\n"
      << "  \"dt_crit\": " << sim.estimate.dt_crit << ",\n"
      << "  \"contact_time\": " << sim.estimate.contact_time << ",\n"
      << "  \"n_steps\": " << steps << ",\n"
      << "  \"simulated_time\": " << sim.system->time() << ",\n"
      << "  \"n_neighbor_rebuilds\": " << sim.system->n_rebuilds() << ",\n"
      << "  \"wall_time\": " << wall << ",\n"
      << "  \"threads\": " << omp_get_max_threads() << ",\n"
      << "  \"particle_steps_per_second\": " << (wall > 0.0 ? n * double(steps) / wall : 0.0);
  if (!statistics.empty()) {
    out << ",\n  \"ice_load_statistics\": {\n    \"from\": " << scene.output.spin_up
        << ",\n    \"history_interval\": " << sim.history_every * sim.dt << ",\n";
    for (std::size_t k = 0; k < statistics.size(); ++k) out << "    " << statistics[k] << (k + 1 < statistics.size() ? ",\n" : "\n");
    out << "  }";
  }
  if (calib) {
    const bool bending = calib->test == "bending";
    out << ",\n  \"calibration\": {\"test\": \"" << calib->test << "\", \"span\": " << calib->span
        << ", \"width\": " << calib->width << ", \"depth\": " << calib->depth << ", \"height\": " << calib->height
        << ", \"gauge\": " << calib->gauge << ", \"youngs_modulus\": " << calib->youngs_modulus << ", \""
        << (bending ? "flexural_strength" : "compressive_strength") << "\": " << calib->strength
        << ", \"peak_force\": " << calib->peak_force << ", \"strain_at_peak\": " << calib->strain_at_peak
        << ", \"failed\": " << (calib->failed ? "true" : "false") << ", \"bonds_broken\": " << calib->bonds_broken << "}";
  }
  out << "\n}\n";
}

}  // namespace

int run_command(const CommonOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1. Scene.
  Scene scene = read_scene(options.scene, options.overrides);
  if (options.output_dir) scene.output.dir = *options.output_dir;
  for (const std::string& k : scene.unused_keys) std::cerr << "brash: warning: unused key " << k << "\n";
  apply_threads(options.threads, scene.run.threads);

  // 2. System and time step.
  Simulation sim = prepare_simulation(scene, options.force_dt);
  dem::DemSystem& sys = *sim.system;
  const double dt_crit0 = sim.estimate.dt_crit;
  std::cerr << "brash: " << sys.particles().size() << " particles, " << sys.bonds().size() << " bonds, dt = " << sim.dt << " s (dt_crit = " << dt_crit0
            << " s, t_c = " << sim.estimate.contact_time << " s), " << sim.n_steps << " steps\n";

  // 3. Output.
  std::error_code ec;
  std::filesystem::create_directories(scene.output.dir, ec);
  if (ec || !std::filesystem::is_directory(scene.output.dir)) {
    throw InputError(scene.output.dir.string() + ": output.dir: cannot create the output directory (" +
                     ec.message() + ")");
  }
  const std::vector<std::int64_t>& ids = scene.output.monitor_particles;
  RootAttributes attrs{kVersion, scene.resolved_toml, sim.dt, std::int64_t(sys.particles().size()),
                       std::int64_t(sys.bonds().size())};
  CoupledStructure* cs = sim.structure.get();
  const std::size_t n_mon = cs ? cs->monitor_nodes.size() : 0;
  HistoryWriter history(scene.output.dir / "history.h5", attrs, history_layout(ids.size(), n_mon, cs != nullptr, sim.calibration != nullptr), ids,
                        cs ? cs->monitor_names : std::vector<std::string>{});
  if (cs) {
    std::cerr << "brash: structure " << scene.structure.model << ", " << cs->built.model->mesh().triangles.size()
              << " triangles, " << cs->substeps << " DEM steps per structure step (coupling limit "
              << cs->coupling_limit << " s)\n";
  }

  std::size_t events_written = 0;
  auto sample = [&]() {
    const dem::EnergyReport e = sys.energy();
    const double energies[8] = {e.kinetic, e.rotational, e.elastic, e.potential, e.dissipated, e.residual,
                                e.water_work, e.external_work};
    bool finite = true;
    for (double v : energies) finite = finite && std::isfinite(v);
    const dem::ParticleId bad = non_finite_particle(sys.particles());
    if (!finite || bad >= 0) {
      history.flush();
      std::ostringstream os;
      os << "unstable at t = " << sys.time() << " s, step " << sys.step_count() << ": ";
      if (bad >= 0) os << "particle " << bad << " has a non-finite position or velocity";
      else os << "the energy is not finite";
      throw InstabilityError(os.str());
    }
    const double t = sys.time();
    history.append(0, &t);
    for (int k = 0; k < 8; ++k) history.append(std::size_t(1 + k), &energies[k]);
    const double broken = double(sys.n_bonds_broken());
    history.append(9, &broken);
    const auto& events = sys.bond_events();
    for (; events_written < events.size(); ++events_written) {
      const dem::BondEvent& ev = events[events_written];
      const double row[5] = {ev.time, ev.position.x(), ev.position.y(), ev.position.z(), double(int(ev.mode))};
      history.append(10, row);
    }
    if (!ids.empty()) {
      const auto& P = sys.particles();
      std::vector<double> pos, vel, ang, frc;
      for (std::int64_t id : ids) {
        const int i = sys.index_of(id);
        for (int c = 0; c < 3; ++c) {
          pos.push_back(P.x[i][c]);
          vel.push_back(P.v[i][c]);
          ang.push_back(P.w[i][c]);
          frc.push_back(P.f[i][c]);
        }
      }
      history.append(11, pos.data());
      history.append(12, vel.data());
      history.append(13, ang.data());
      history.append(14, frc.data());
    }
    if (cs) {
      std::size_t k = ids.empty() ? 11 : 15;
      const coupling::StructureContacts::IceLoad load = cs->contacts->take_ice_load();
      const dem::Vec3 f = load.duration > 0 ? dem::Vec3(load.force_impulse / load.duration) : dem::Vec3::Zero();
      const dem::Vec3 mo = load.duration > 0 ? dem::Vec3(load.moment_impulse / load.duration) : dem::Vec3::Zero();
      history.append(k++, f.data());
      history.append(k++, mo.data());
      history.append(k++, load.force_max.data());
      const double es = cs->model->energy();
      history.append(k++, &es);
      // Force and moment the supports exert on the structure, about (0, 0, base_z).
      double reaction[6] = {0, 0, 0, 0, 0, 0};
      if (scene.structure.model == "rigid") {
        for (int c = 0; c < 3; ++c) {
          reaction[c] = -f[c];
          reaction[3 + c] = -mo[c];
        }
      } else {
        const fem::ShellModel& m = *cs->built.model;
        const Eigen::VectorXd r = m.support_reactions(cs->model->displacement(), cs->model->velocity(),
                                                      cs->model->acceleration(), cs->stepper->last_loads(),
                                                      cs->rayleigh.mass_factor, cs->rayleigh.stiffness_factor);
        const dem::Vec3 o(0, 0, cs->built.base_z);
        dem::Vec3 rf = dem::Vec3::Zero(), rm = dem::Vec3::Zero();
        for (int node = 0; node < int(m.mesh().nodes.size()); ++node) {
          const dem::Vec3 fn = r.segment<3>(6 * node), mn = r.segment<3>(6 * node + 3);
          rf += fn;
          rm += (cs->built.model->mesh().nodes[node] - o).cross(fn) + mn;
        }
        for (int c = 0; c < 3; ++c) {
          reaction[c] = rf[c];
          reaction[3 + c] = rm[c];
        }
      }
      history.append(k++, reaction);
      if (n_mon > 0) {
        std::vector<double> u, v, a;
        for (int node : cs->monitor_nodes)
          for (int c = 0; c < 3; ++c) {
            u.push_back(cs->model->displacement()(6 * node + c));
            v.push_back(cs->model->velocity()(6 * node + c));
            a.push_back(cs->model->acceleration()(6 * node + c));
          }
        history.append(k++, u.data());
        history.append(k++, v.data());
        history.append(k++, a.data());
      }
    }
    if (sim.calibration) {
      const CalibrationProbe::Sample c = sim.calibration->measure(sys);
      const double values[4] = {c.displacement, c.force, c.stress, c.strain};
      for (int q = 0; q < 4; ++q) history.append(history.n_series() - 4 + std::size_t(q), &values[q]);
    }
    history.end_sample();
  };

  // VTK frames (ParaView): particles, structure, structure contacts; .pvd series rewritten per frame.
  const std::int64_t vtk_every =
      scene.output.vtk_interval > 0.0 ? std::max<std::int64_t>(1, std::llround(scene.output.vtk_interval / sim.dt)) : 0;
  std::filesystem::path vtk_dir = scene.output.dir / "vtk";
  std::unique_ptr<PvdSeries> pvd_particles, pvd_structure, pvd_contacts;
  if (vtk_every > 0) {
    std::filesystem::create_directories(vtk_dir, ec);
    if (ec) throw InputError(vtk_dir.string() + ": cannot create the VTK directory (" + ec.message() + ")");
    pvd_particles = std::make_unique<PvdSeries>(vtk_dir / "particles.pvd");
    if (cs) {
      pvd_structure = std::make_unique<PvdSeries>(vtk_dir / "structure.pvd");
      pvd_contacts = std::make_unique<PvdSeries>(vtk_dir / "contacts.pvd");
    }
  }
  int frame = 0;
  auto write_frame = [&]() {
    char name[64];
    const auto& P = sys.particles();
    std::vector<double> xyz;
    PointArray id{"id", 1, {}}, radius{"radius", 1, {}}, vel{"velocity", 3, {}}, ang{"angular_velocity", 3, {}},
        frc{"force", 3, {}}, mat{"material", 1, {}}, floe{"floe_id", 1, {}};
    for (std::size_t i = 0; i < P.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        xyz.push_back(P.x[i][c]);
        vel.values.push_back(P.v[i][c]);
        ang.values.push_back(P.w[i][c]);
        frc.values.push_back(P.f[i][c]);
      }
      id.values.push_back(double(P.id[i]));
      radius.values.push_back(P.radius[i]);
      mat.values.push_back(double(P.material[i]));
      floe.values.push_back(double(P.floe[i]));
    }
    std::snprintf(name, sizeof name, "particles_%05d.vtu", frame);
    write_points_vtu(vtk_dir / name, xyz, {id, radius, vel, ang, frc, mat, floe});
    pvd_particles->add(sys.time(), name);
    if (cs) {
      const fem::ShellModel& m = *cs->built.model;
      const auto& mesh = m.mesh();
      const Eigen::VectorXd& u = cs->model->displacement();
      const Eigen::VectorXd& v = cs->model->velocity();
      std::vector<double> disp;
      PointArray d{"displacement", 3, {}}, vv{"velocity", 3, {}}, rot{"rotation", 3, {}};
      for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
        for (int c = 0; c < 3; ++c) {
          d.values.push_back(u(Eigen::Index(6 * n + c)));
          vv.values.push_back(v(Eigen::Index(6 * n + c)));
          rot.values.push_back(u(Eigen::Index(6 * n + 3 + c)));
        }
      PointArray pressure{"contact_pressure", 1, std::vector<double>(mesh.triangles.size(), 0.0)};
      PointArray membrane{"membrane_forces", 3, {}}, bending{"bending_moments", 3, {}};
      for (const auto& c : cs->contacts->contacts()) pressure.values[std::size_t(c.triangle)] += c.normal_force;
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const std::array<fem::Vec3, 3> corners{mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]};
        pressure.values[t] /= 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm();
        if (scene.structure.model != "rigid") {
          Eigen::Matrix<double, 18, 1> ue;
          for (int a = 0; a < 3; ++a) ue.segment<6>(6 * a) = u.segment<6>(6 * tri[a]);
          const fem::ShellResultants r = fem::shell_resultants(corners, m.thickness(int(t)), m.material(int(t)), ue);
          for (int c = 0; c < 3; ++c) {
            membrane.values.push_back(r.membrane[c]);
            bending.values.push_back(r.bending[c]);
          }
        } else {
          membrane.values.insert(membrane.values.end(), 3, 0.0);
          bending.values.insert(bending.values.end(), 3, 0.0);
        }
      }
      disp = d.values;
      std::snprintf(name, sizeof name, "structure_%05d.vtu", frame);
      write_shell_vtu(vtk_dir / name, mesh, {d, vv, rot}, {pressure, membrane, bending}, &disp);
      pvd_structure->add(sys.time(), name);
      std::vector<double> cxyz;
      PointArray cf{"force", 3, {}}, cn{"normal", 3, {}}, cid{"particle", 1, {}};
      for (const auto& c : cs->contacts->contacts()) {
        for (int k = 0; k < 3; ++k) {
          cxyz.push_back(c.point[k]);
          cf.values.push_back(-c.force[k]);  // on the structure
          cn.values.push_back(c.normal[k]);
        }
        cid.values.push_back(double(c.particle));
      }
      std::snprintf(name, sizeof name, "contacts_%05d.vtu", frame);
      write_points_vtu(vtk_dir / name, cxyz, {cf, cn, cid});
      pvd_contacts->add(sys.time(), name);
    }
    ++frame;
  };
  if (vtk_every > 0) write_frame();

  // 4. Step.
  g_signal.store(0);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Progress progress(sim.n_steps * sim.dt, sim.n_steps);
  std::int64_t rebuilds = sys.n_rebuilds();
  const double v_imp0 = sim.impact_speed;
  for (std::int64_t s = 1; s <= sim.n_steps; ++s) {
    sim.step();
    if (cs && cs->contacts->behind_skin() >= 0) {
      history.flush();
      std::ostringstream os;
      os << "unstable at t = " << sys.time() << " s, step " << sys.step_count() << ": particle "
         << cs->contacts->behind_skin() << " is behind the structure's skin (it went through the structure); "
         << "lower run.dt or structure.substeps";
      throw InstabilityError(os.str());
    }
    if (sys.n_rebuilds() != rebuilds) {
      // Re-estimate the critical step on the new neighbour list (warm-started power iteration).
      rebuilds = sys.n_rebuilds();
      const double v_imp = sim.impact_speed_auto ? std::max(v_imp0, default_impact_speed(sys.max_speed())) : v_imp0;
      const dem::TimeStepEstimate est = sys.estimate_time_step(v_imp, 10);
      if (sim.dt > 1.1 * est.dt_crit && !sim.force_dt) {
        history.flush();
        std::ostringstream os;
        os << "unstable at t = " << sys.time() << " s, step " << sys.step_count() << ": dt = " << sim.dt
           << " s exceeds the current critical step " << est.dt_crit << " s by more than 10 % (impact speed "
           << v_imp << " m/s); lower run.dt or run.dt_safety";
        throw InstabilityError(os.str());
      }
    }
    if (s % sim.history_every == 0) sample();
    if (vtk_every > 0 && s % vtk_every == 0) write_frame();
    progress.update(sys.time(), s);
    if (const int sig = g_signal.load()) {
      history.flush();
      progress.finish();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      history.close(wall);
      std::cerr << "brash: stopped by signal " << sig << " at t = " << sys.time() << " s; history kept\n";
      return 128 + sig;
    }
    if (sim.calibration && sim.calibration->done()) {
      std::cerr << "brash: the specimen failed at t = " << sys.time() << " s; calibration test complete\n";
      break;
    }
  }
  const std::int64_t steps_done = sys.step_count();
  progress.update(sys.time(), steps_done, true);
  progress.finish();

  // 5. Close and summarize.
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  history.close(wall);
  // Statistics of the stored series (PHYSICS.md §4), the same numbers `brash stats` gives.
  std::vector<std::string> stats;
  if (cs) {
    const RunLoadStatistics r = history_load_statistics(scene.output.dir / "history.h5", scene.output.spin_up);
    const char* names[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) {
      const LoadStatistics& st = r.direction[std::size_t(d)];
      std::ostringstream os;
      os.precision(10);
      os << "\"" << names[d] << "\": {\"mean\": " << st.mean << ", \"significant\": " << st.significant
         << ", \"maximum\": " << st.maximum << ", \"peaks\": " << st.n_peaks << "}";
      stats.push_back(os.str());
    }
  }
  std::optional<CalibrationResult> calib;
  if (sim.calibration) {
    calib = sim.calibration->result(sys);
    const bool bending = calib->test == "bending";
    std::cout.precision(4);
    std::cout << "calibration (" << (bending ? "three-point bending" : "uniaxial compression") << "): specimen "
              << (bending ? calib->span : calib->gauge) << " m " << (bending ? "span" : "gauge") << ", "
              << calib->width << " m x " << (bending ? calib->height : calib->depth) << " m section\n"
              << "  Young's modulus      " << calib->youngs_modulus / 1e9 << " GPa\n"
              << "  " << (bending ? "flexural strength    " : "compressive strength ") << calib->strength / 1e6
              << " MPa at strain " << calib->strain_at_peak << (calib->failed ? "" : " (no failure: the peak so far)")
              << "\n  bonds broken         " << calib->bonds_broken << "\n";
  }
  write_summary(scene.output.dir / "summary.json", scene, sim, steps_done, wall, stats, calib ? &*calib : nullptr);
  std::cerr << "brash: done in " << wall << " s; wrote " << (scene.output.dir / "history.h5").string() << " and "
            << (scene.output.dir / "summary.json").string() << "\n";
  return 0;
}

}  // namespace brash::app
