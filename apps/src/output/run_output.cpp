#include "brash/app/output/run_output.h"

#include <cmath>
#include <sstream>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"
#include "brash/dem/bond.h"

namespace brash::app {
namespace {

// Series of history.h5 in the order the sampler appends them.
std::vector<HistoryWriter::Series> history_layout(std::size_t k, std::size_t n_monitors, bool structure,
                                                  bool calibration, std::size_t sectors) {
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
    s.push_back({"/waterline/pressure", "Pa", {sectors}});
    s.push_back({"/waterline/excursion", "m", {sectors}});
    s.push_back({"/waterline/abrasion", "m", {sectors}});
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

}  // namespace

RunOutput::RunOutput(const Scene& scene, Simulation& sim, dem::StateArchive* restart)
    : scene_(scene), sim_(sim) {
  const dem::DemSystem& sys = *sim.system;
  const std::vector<std::int64_t>& ids = scene.output.monitor_particles;
  CoupledStructure* cs = sim.structure.get();
  const std::size_t n_mon = cs ? cs->monitor_nodes.size() : 0;
  std::vector<HistoryWriter::Series> layout =
      history_layout(ids.size(), n_mon, cs != nullptr, sim.calibration != nullptr,
                     cs ? std::size_t(cs->waterline->sectors()) : 0);
  const std::filesystem::path file = scene.output.dir / "history.h5";
  vtk_every_ = scene.output.vtk_interval > 0.0
                   ? std::max<std::int64_t>(1, std::llround(scene.output.vtk_interval / sim.dt))
                   : 0;
  vtk_dir_ = scene.output.dir / "vtk";
  if (vtk_every_ > 0) {
    std::error_code ec;
    std::filesystem::create_directories(vtk_dir_, ec);
    if (ec) throw InputError(vtk_dir_.string() + ": cannot create the VTK directory (" + ec.message() + ")");
    pvd_particles_ = std::make_unique<PvdSeries>(vtk_dir_ / "particles.pvd");
    if (!sys.bonds().empty()) pvd_bonds_ = std::make_unique<PvdSeries>(vtk_dir_ / "bonds.pvd");
    if (cs) {
      pvd_structure_ = std::make_unique<PvdSeries>(vtk_dir_ / "structure.pvd");
      pvd_contacts_ = std::make_unique<PvdSeries>(vtk_dir_ / "contacts.pvd");
    }
  }
  {
    const dem::EnergyReport e0 = sys.energy();
    energy_in0_ = e0.kinetic + e0.rotational + std::abs(e0.elastic);
    potential0_ = e0.potential;
  }
  if (restart) {
    std::vector<std::int64_t> rows;
    restart->integers("output/history_rows", rows);
    history_ = std::make_unique<HistoryWriter>(file, layout, rows);
    archive_state(*restart);
  } else {
    RootAttributes attrs{kVersion,
                         scene.resolved_toml,
                         sim.dt,
                         std::int64_t(sys.particles().size()),
                         std::int64_t(sys.bonds().size()),
                         cs ? 2.0 * cs->outer_radius : 0.0};
    std::vector<HistoryWriter::Fixed> fixed;
    if (cs)
      fixed.push_back(
          {"/waterline/sector_angle", "degree (sector centres from +x)", cs->waterline->sector_angles()});
    if (cs && !cs->frequencies.empty())
      fixed.push_back({"/structure/modes/frequency", "Hz", cs->frequencies});
    history_ = std::make_unique<HistoryWriter>(file, attrs, layout, ids,
                                               cs ? cs->monitor_names : std::vector<std::string>{}, fixed);
  }
}

void RunOutput::archive_state(dem::StateArchive& ar) {
  if (!ar.loading()) {
    std::vector<std::int64_t> rows = history_->rows();
    ar.integers("output/history_rows", rows);
  }
  std::int64_t events = std::int64_t(events_written_);
  ar.value("output/bond_events_written", events);
  events_written_ = std::size_t(events);
  ar.value("output/vtk_frames", frame_);
  ar.value("output/energy_in0", energy_in0_);
  ar.value("output/potential0", potential0_);
  // The frames' times; the file names follow from the frame numbers.
  std::vector<double> times;
  if (!ar.loading() && pvd_particles_)
    for (const auto& e : pvd_particles_->entries()) times.push_back(e.first);
  ar.doubles("output/vtk_times", times);
  if (ar.loading() && pvd_particles_) {
    auto entries = [&](const char* stem) {
      std::vector<std::pair<double, std::string>> e;
      char name[64];
      for (std::size_t k = 0; k < times.size(); ++k) {
        std::snprintf(name, sizeof name, "%s_%05d.vtu", stem, int(k));
        e.emplace_back(times[k], name);
      }
      return e;
    };
    pvd_particles_->reset(entries("particles"));
    if (pvd_bonds_) pvd_bonds_->reset(entries("bonds"));
    if (pvd_structure_) pvd_structure_->reset(entries("structure"));
    if (pvd_contacts_) pvd_contacts_->reset(entries("contacts"));
  }
}

std::optional<std::string> RunOutput::sample() {
  dem::DemSystem& sys = *sim_.system;
  const std::vector<std::int64_t>& ids = scene_.output.monitor_particles;
  CoupledStructure* cs = sim_.structure.get();
  const std::size_t n_mon = cs ? cs->monitor_nodes.size() : 0;
  const dem::EnergyReport e = sys.energy();
  const double energies[8] = {e.kinetic,    e.rotational, e.elastic,    e.potential,
                              e.dissipated, e.residual,   e.water_work, e.external_work};
  bool finite = true;
  for (double v : energies) finite = finite && std::isfinite(v);
  const dem::ParticleId bad = non_finite_particle(sys.particles());
  if (!finite || bad >= 0) {
    std::ostringstream os;
    if (bad >= 0)
      os << "particle " << bad << " has a non-finite position or velocity";
    else
      os << "the energy is not finite";
    return os.str();
  }
  {
    // Runaway: energy created out of nothing (the balance, the structure's energy counted in) beyond
    // half of all the energy that was there at the start, entered, left or changed form since.
    const double created = e.residual + (cs ? cs->model->energy() : 0.0);
    const double budget = energy_in0_ + std::abs(e.water_work) + std::abs(e.external_work) +
                          std::abs(e.dissipated) + std::abs(e.potential - potential0_) + std::abs(e.elastic);
    if (created > 0.5 * budget + 1e-9) {
      std::ostringstream os;
      os << "the energy balance has run away: " << created << " J created against " << budget
         << " J present, entered or converted (kinetic, rotational, elastic, potential change, water and "
            "pusher work, dissipated); lower run.dt or run.dt_safety";
      return os.str();
    }
  }
  const double t = sys.time();
  history_->append(0, &t);
  for (int k = 0; k < 8; ++k) history_->append(std::size_t(1 + k), &energies[k]);
  const double broken = double(sys.n_bonds_broken());
  history_->append(9, &broken);
  const auto& events = sys.bond_events();
  for (; events_written_ < events.size(); ++events_written_) {
    const dem::BondEvent& ev = events[events_written_];
    const double row[5] = {ev.time, ev.position.x(), ev.position.y(), ev.position.z(), double(int(ev.mode))};
    history_->append(10, row);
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
    history_->append(11, pos.data());
    history_->append(12, vel.data());
    history_->append(13, ang.data());
    history_->append(14, frc.data());
  }
  if (cs) {
    std::size_t k = ids.empty() ? 11 : 15;
    const coupling::StructureContacts::IceLoad load = cs->contacts->take_ice_load();
    const dem::Vec3 f = load.duration > 0 ? dem::Vec3(load.force_impulse / load.duration) : dem::Vec3::Zero();
    const dem::Vec3 mo =
        load.duration > 0 ? dem::Vec3(load.moment_impulse / load.duration) : dem::Vec3::Zero();
    history_->append(k++, f.data());
    history_->append(k++, mo.data());
    history_->append(k++, load.force_max.data());
    const double es = cs->model->energy();
    history_->append(k++, &es);
    // Force and moment the supports exert on the structure, about (0, 0, base_z).
    double reaction[6] = {0, 0, 0, 0, 0, 0};
    if (scene_.structure.model == "rigid") {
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
    history_->append(k++, reaction);
    const std::vector<double> pressure = cs->waterline->take_pressure();
    history_->append(k++, pressure.data());
    history_->append(k++, cs->waterline->excursion().data());
    history_->append(k++, cs->waterline->abrasion().data());
    if (n_mon > 0) {
      std::vector<double> u, v, a;
      for (int node : cs->monitor_nodes)
        for (int c = 0; c < 3; ++c) {
          u.push_back(cs->model->displacement()(6 * node + c));
          v.push_back(cs->model->velocity()(6 * node + c));
          a.push_back(cs->model->acceleration()(6 * node + c));
        }
      history_->append(k++, u.data());
      history_->append(k++, v.data());
      history_->append(k++, a.data());
    }
  }
  if (sim_.calibration) {
    const CalibrationProbe::Sample c = sim_.calibration->measure(sys);
    const double values[4] = {c.displacement, c.force, c.stress, c.strain};
    for (int q = 0; q < 4; ++q) history_->append(history_->n_series() - 4 + std::size_t(q), &values[q]);
  }
  history_->end_sample();
  return std::nullopt;
}

void RunOutput::write_frame() {
  dem::DemSystem& sys = *sim_.system;
  CoupledStructure* cs = sim_.structure.get();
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
  std::snprintf(name, sizeof name, "particles_%05d.vtu", frame_);
  write_points_vtu(vtk_dir_ / name, xyz, {id, radius, vel, ang, frc, mat, floe});
  pvd_particles_->add(sys.time(), name);
  if (pvd_bonds_) {
    // Bonds as lines between the particle centres: outer-fibre stresses, normal force, broken flag.
    std::vector<std::array<int, 2>> lines;
    PointArray sigma{"sigma_max", 1, {}}, tau{"tau_max", 1, {}}, fn{"normal_force", 1, {}},
        broken{"broken", 1, {}};
    const auto& bonds = sys.bonds();
    for (std::size_t k = 0; k < bonds.size(); ++k) {
      lines.push_back({sys.bond_index_a(k), sys.bond_index_b(k)});
      const bool b = bonds[k].broken;
      sigma.values.push_back(b ? 0.0 : dem::bond_sigma(bonds[k]));
      tau.values.push_back(b ? 0.0 : dem::bond_tau(bonds[k]));
      fn.values.push_back(b ? 0.0 : bonds[k].normal_force);
      broken.values.push_back(b ? 1.0 : 0.0);
    }
    std::snprintf(name, sizeof name, "bonds_%05d.vtu", frame_);
    write_lines_vtu(vtk_dir_ / name, xyz, lines, {sigma, tau, fn, broken});
    pvd_bonds_->add(sys.time(), name);
  }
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
      if (scene_.structure.model != "rigid") {
        Eigen::Matrix<double, 18, 1> ue;
        for (int a = 0; a < 3; ++a) ue.segment<6>(6 * a) = u.segment<6>(6 * tri[a]);
        const fem::ShellResultants r =
            fem::shell_resultants(corners, m.thickness(int(t)), m.material(int(t)), ue);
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
    std::snprintf(name, sizeof name, "structure_%05d.vtu", frame_);
    write_shell_vtu(vtk_dir_ / name, mesh, {d, vv, rot}, {pressure, membrane, bending}, &disp);
    pvd_structure_->add(sys.time(), name);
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
    std::snprintf(name, sizeof name, "contacts_%05d.vtu", frame_);
    write_points_vtu(vtk_dir_ / name, cxyz, {cf, cn, cid});
    pvd_contacts_->add(sys.time(), name);
  }
  ++frame_;
}

}  // namespace brash::app
