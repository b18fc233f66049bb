#include "brash/app/output/vtk_frames.h"

#include <bit>
#include <cstdio>

#include "brash/app/errors.h"
#include "brash/dem/bond.h"
#include "brash/fem/shell_element.h"

namespace brash::app {

VtkFrames::VtkFrames(Simulation& sim, const std::filesystem::path& dir, std::int64_t every)
    : sim_(sim), dir_(dir), every_(every) {
  if (every_ <= 0) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw OutputError(dir_.string() + ": cannot create the VTK directory (" + ec.message() + ")");
  particles_ = std::make_unique<PvdSeries>(dir_ / "particles.pvd");
  if (!sim.system->bonds().empty()) bonds_ = std::make_unique<PvdSeries>(dir_ / "bonds.pvd");
  if (!sim.system->bodies().empty()) bodies_ = std::make_unique<PvdSeries>(dir_ / "bodies.pvd");
  if (sim.structure) {
    structure_ = std::make_unique<PvdSeries>(dir_ / "structure.pvd");
    contacts_ = std::make_unique<PvdSeries>(dir_ / "contacts.pvd");
  }
}

void VtkFrames::archive_state(dem::StateArchive& ar) {
  ar.value("output/vtk_frames", frame_);
  // The frames' times; the file names follow from the frame numbers.
  std::vector<double> times;
  if (!ar.loading() && particles_)
    for (const auto& e : particles_->entries()) times.push_back(e.first);
  ar.doubles("output/vtk_times", times);
  if (ar.loading() && particles_) {
    auto entries = [&](const char* stem) {
      std::vector<std::pair<double, std::string>> e;
      char name[64];
      for (std::size_t k = 0; k < times.size(); ++k) {
        std::snprintf(name, sizeof name, "%s_%05d.vtu", stem, int(k));
        e.emplace_back(times[k], name);
      }
      return e;
    };
    particles_->reset(entries("particles"));
    if (bonds_) bonds_->reset(entries("bonds"));
    if (bodies_) bodies_->reset(entries("bodies"));
    if (structure_) structure_->reset(entries("structure"));
    if (contacts_) contacts_->reset(entries("contacts"));
  }
}

void VtkFrames::write() {
  const double t = sim_.system->time();
  char name[64];
  std::snprintf(name, sizeof name, "particles_%05d.vtu", frame_);
  write_particles(name);
  particles_->add(t, name);
  if (bonds_) {
    std::snprintf(name, sizeof name, "bonds_%05d.vtu", frame_);
    write_bonds(name);
    bonds_->add(t, name);
  }
  if (bodies_) {
    std::snprintf(name, sizeof name, "bodies_%05d.vtu", frame_);
    write_bodies(name);
    bodies_->add(t, name);
  }
  if (structure_) {
    std::snprintf(name, sizeof name, "structure_%05d.vtu", frame_);
    write_structure(name);
    structure_->add(t, name);
    std::snprintf(name, sizeof name, "contacts_%05d.vtu", frame_);
    write_contacts(name);
    contacts_->add(t, name);
  }
  ++frame_;
}

void VtkFrames::write_particles(const char* name) {
  const auto& P = sim_.system->particles();
  xyz_.clear();
  PointArray id{"id", 1, {}}, radius{"radius", 1, {}}, vel{"velocity", 3, {}}, ang{"angular_velocity", 3, {}},
      frc{"force", 3, {}}, mat{"material", 1, {}}, floe{"floe_id", 1, {}}, bonded{"bonded_faces", 1, {}};
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      xyz_.push_back(P.x[i][c]);
      vel.values.push_back(P.v[i][c]);
      ang.values.push_back(P.w[i][c]);
      frc.values.push_back(P.f[i][c]);
    }
    id.values.push_back(double(P.id[i]));
    radius.values.push_back(P.radius[i]);
    mat.values.push_back(double(P.material[i]));
    floe.values.push_back(double(P.floe[i]));
    // A lattice cell's faces joined by an intact bond (a rigid floe's inner faces count too).
    bonded.values.push_back(double(std::popcount(unsigned(P.faces[i]))));
  }
  write_points_vtu(dir_ / name, xyz_, {id, radius, vel, ang, frc, mat, floe, bonded});
}

// Rigid floes as points at their centres: the body frame (principal axes, unit vectors, axis 1 of the
// smallest moment), principal moments, mass, velocity, angular velocity (glyphs in ParaView).
void VtkFrames::write_bodies(const char* name) {
  std::vector<double> xyz;
  PointArray floe{"floe_id", 1, {}}, mass{"mass", 1, {}}, vel{"velocity", 3, {}},
      ang{"angular_velocity", 3, {}}, a1{"axis_1", 3, {}}, a2{"axis_2", 3, {}}, a3{"axis_3", 3, {}},
      moments{"principal_moments", 3, {}};
  for (const dem::RigidBody& b : sim_.system->bodies()) {
    const dem::Vec3 w = b.omega();
    const Eigen::Matrix3d R = b.q.toRotationMatrix();
    for (int c = 0; c < 3; ++c) {
      xyz.push_back(b.x[c]);
      vel.values.push_back(b.v[c]);
      ang.values.push_back(w[c]);
      a1.values.push_back(R(c, 0));
      a2.values.push_back(R(c, 1));
      a3.values.push_back(R(c, 2));
      moments.values.push_back(b.inertia[c]);
    }
    floe.values.push_back(double(b.floe));
    mass.values.push_back(b.mass);
  }
  write_points_vtu(dir_ / name, xyz, {floe, mass, vel, ang, a1, a2, a3, moments});
}

// Bonds as lines between the particle centres: outer-fibre stresses, normal force, broken flag. A
// bond across a periodic face ends at its far particle's image (a point past the face).
void VtkFrames::write_bonds(const char* name) {
  const dem::DemSystem& sys = *sim_.system;
  std::vector<std::array<int, 2>> lines;
  PointArray sigma{"sigma_max", 1, {}}, tau{"tau_max", 1, {}}, fn{"normal_force", 1, {}},
      broken{"broken", 1, {}};
  const auto& bonds = sys.bonds();
  std::vector<double> points;  // xyz_ and the images, filled at the first bond across a face
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const int end_a = sys.bond_index_a(k), end_b = sys.bond_index_b(k);
    const dem::Vec3 shift = sys.bond_shift(k);
    if (shift.isZero(0.0)) {
      lines.push_back({end_a, end_b});
    } else {
      if (points.empty()) points = xyz_;
      for (int c = 0; c < 3; ++c) points.push_back(xyz_[std::size_t(3 * end_b + c)] + shift[c]);
      lines.push_back({end_a, int(points.size() / 3) - 1});
    }
    const bool b = bonds[k].broken;
    sigma.values.push_back(b ? 0.0 : dem::bond_sigma(bonds[k]));
    tau.values.push_back(b ? 0.0 : dem::bond_tau(bonds[k]));
    fn.values.push_back(b ? 0.0 : bonds[k].normal_force);
    broken.values.push_back(b ? 1.0 : 0.0);
  }
  write_lines_vtu(dir_ / name, points.empty() ? xyz_ : points, lines, {sigma, tau, fn, broken});
}

// The shell warped by its displacement: contact pressure, membrane forces, bending moments.
void VtkFrames::write_structure(const char* name) {
  const CoupledStructure& cs = *sim_.structure;
  const fem::ShellModel& m = *cs.built.model;
  const auto& mesh = m.mesh();
  const Eigen::VectorXd& u = cs.model->displacement();
  const Eigen::VectorXd& v = cs.model->velocity();
  PointArray d{"displacement", 3, {}}, vv{"velocity", 3, {}}, rot{"rotation", 3, {}};
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    for (int c = 0; c < 3; ++c) {
      d.values.push_back(u(Eigen::Index(6 * n + c)));
      vv.values.push_back(v(Eigen::Index(6 * n + c)));
      rot.values.push_back(u(Eigen::Index(6 * n + 3 + c)));
    }
  PointArray pressure{"contact_pressure", 1, std::vector<double>(mesh.triangles.size(), 0.0)};
  PointArray membrane{"membrane_forces", 3, {}}, bending{"bending_moments", 3, {}};
  for (const auto& c : cs.contacts->contacts()) pressure.values[std::size_t(c.triangle)] += c.normal_force;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::array<fem::Vec3, 3> corners{mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]};
    pressure.values[t] /= 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm();
    if (cs.kind != StructureKind::rigid) {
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
  const std::vector<double> disp = d.values;
  write_shell_vtu(dir_ / name, mesh, {d, vv, rot}, {pressure, membrane, bending}, &disp);
}

// Structure contact points: the force on the structure, the normal, the particle.
void VtkFrames::write_contacts(const char* name) {
  std::vector<double> cxyz;
  PointArray cf{"force", 3, {}}, cn{"normal", 3, {}}, cid{"particle", 1, {}};
  for (const auto& c : sim_.structure->contacts->contacts()) {
    for (int k = 0; k < 3; ++k) {
      cxyz.push_back(c.point[k]);
      cf.values.push_back(-c.force[k]);
      cn.values.push_back(c.normal[k]);
    }
    cid.values.push_back(double(c.particle));
  }
  write_points_vtu(dir_ / name, cxyz, {cf, cn, cid});
}

}  // namespace brash::app
