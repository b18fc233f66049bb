// Particle–structure coupling (docs/design/PHYSICS.md §3; issue "Coupling"): contact on triangulated surfaces
// against the analytic plane, Chung & Ooi test 2 on a triangulated rigid plate, momentum and energy
// of a sphere hitting a shell plate, the settled deflection under a resting sphere, and rigid,
// modal and shell models against each other on a stiff pile.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>

#include "brash/coupling/coupled_stepper.h"
#include "brash/coupling/sphere_triangle.h"
#include "brash/coupling/structure_contacts.h"
#include "brash/coupling/structure_model.h"
#include "brash/coupling/structure_surface.h"
#include "brash/dem/dem_system.h"
#include "brash/fem/mesh.h"
#include "brash/fem/shell_model.h"
#include "brash/fem/static_solver.h"

using namespace brash;
using coupling::StructureSurface;
using coupling::Vec3;

namespace {

// Square plate [0, a]² at z = 0, n×n cells split by their lower-left–upper-right diagonal, wound
// counter-clockwise (normal +z).
fem::TriangleMesh plate_mesh(int n, double a) {
  fem::TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.nodes.emplace_back(a * i / n, a * j / n, 0.0);
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  fem::PhysicalGroup edge{"edge", 1, {}, {}};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == n) edge.nodes.push_back(id(i, j));
  m.groups.push_back(edge);
  return m;
}

// A fan of `k` slim triangles around the centre of a disc of radius r (normal +z).
fem::TriangleMesh fan_mesh(int k, double r) {
  fem::TriangleMesh m;
  m.nodes.emplace_back(0.0, 0.0, 0.0);
  for (int s = 0; s < k; ++s)
    m.nodes.emplace_back(r * std::cos(2 * M_PI * s / k), r * std::sin(2 * M_PI * s / k), 0.0);
  for (int s = 0; s < k; ++s) m.triangles.push_back({0, 1 + s, 1 + (s + 1) % k});
  return m;
}

// A steel plate a×a, thickness t, 8×8 cells, clamped at its edge (lumped mass), with its contact
// surface (normal +z) and the contacts of `sys`'s particles on it (material index 1).
fem::ShellModel clamped_plate_model(double t, double a) {
  fem::ShellModel m(plate_mesh(8, a), t, fem::ShellMaterial{2.1e11, 0.3, 7850.0});
  for (int n : m.mesh().group("edge")->nodes) m.fix_all(n);
  m.assemble(fem::MassKind::lumped);
  return m;
}

struct ClampedPlate {
  fem::ShellModel model;
  StructureSurface surf;
  coupling::StructureContacts sc;
  ClampedPlate(dem::DemSystem& sys, double t, double a)
      : model(clamped_plate_model(t, a)),
        surf(model.mesh(), std::vector<double>(model.mesh().triangles.size(), 0.5 * t), false,
             StructureSurface::Outward::winding),
        sc(surf, sys.pair_table(), dem::ContactSettings{}, 1, Vec3::Zero()) {
    sys.set_external_contacts(&sc);
  }
};

const dem::Material kIce{"ice", 910.0, 1e9, 0.33, 1.0, 0.0, false, -5};
const dem::Material kRigid{"plate", 7850.0, 0.0, 0.0, 1.0, 0.0, true, -5};
const dem::Material kSteel{"steel", 7850.0, 2.1e11, 0.3, 1.0, 0.0, false, -5};

dem::SphereInit sphere(const Vec3& x, double r, double rho, const Vec3& v = Vec3::Zero()) {
  dem::SphereInit s;
  s.id = 0;
  s.position = x;
  s.velocity = v;
  s.radius = r;
  s.mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  s.inertia = 0.4 * s.mass * r * r;
  s.material = 0;
  return s;
}

// Normal force of one sphere held at x against a surface (no motion, dt = 0), and the contact count.
struct StaticProbe {
  dem::DemSystem sys;
  StructureSurface surf;
  coupling::StructureContacts sc;
  StaticProbe(const fem::TriangleMesh& mesh, double half_t, double r, StructureSurface::Outward out)
      : sys({kIce, kRigid},
            dem::DemSettings{dem::ContactSettings{}, Vec3::Zero(), 0.0, 0.0, dem::WaterSettings{}}),
        surf(mesh, std::vector<double>(mesh.triangles.size(), half_t), false, out),
        sc(surf, sys.pair_table(), dem::ContactSettings{}, 1, Vec3::Zero()) {
    sys.add_sphere(sphere(Vec3(0, 0, 10), r, 910.0));
  }
  std::pair<double, int> force_at(const Vec3& x) {
    sys.particles().x[0] = x;
    std::vector<Vec3> f(1, Vec3::Zero()), t(1, Vec3::Zero());
    sc.add_forces(sys.particles(), sys.particles().v, sys.particles().w, f, t, 0.0);
    double fn = 0;
    for (const auto& c : sc.contacts()) fn += c.normal_force;
    return {fn, int(sc.contacts().size())};
  }
};

double hertz_plane(double r, double overlap) {
  const double e_star = kIce.youngs_modulus / (1 - kIce.poisson_ratio * kIce.poisson_ratio);
  return 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(overlap, 1.5);
}

}  // namespace

// A sphere pressed onto a flat mesh and slid across faces, edges and vertices: exactly one contact
// and the analytic plane's force everywhere (so no jump), for spheres 0.1×, 1× and 10× the triangle
// size, on a regular mesh and on a fan of 64 slim triangles.
TEST(Coupling, FlatMeshGivesThePlaneForceAcrossEdgesAndVertices) {
  const fem::TriangleMesh plate = plate_mesh(20, 1.0), fan = fan_mesh(64, 0.5);
  const double h = 0.005, tri = 0.05;
  for (double scale : {0.1, 1.0, 10.0}) {
    const double r = scale * tri, overlap = 1e-3 * r;
    const double ref = hertz_plane(r, overlap);
    StaticProbe on_plate(plate, h, r, StructureSurface::Outward::winding),
        on_fan(fan, h, r, StructureSurface::Outward::winding);
    for (int k = 0; k <= 400; ++k) {
      const double s = double(k) / 400.0;
      // Path 1 along the cells' diagonals (through vertices and along diagonal edges), path 2 along
      // the grid line y = 0.5 (along edges), path 3 across the fan's centre.
      const Vec3 p1(0.3 + 0.4 * s, 0.3 + 0.4 * s, r + h - overlap), p2(0.3 + 0.4 * s, 0.5, r + h - overlap);
      const Vec3 p3(-0.2 + 0.4 * s, 0.013 * s, r + h - overlap);
      for (const auto& [probe, p] :
           {std::pair{&on_plate, p1}, std::pair{&on_plate, p2}, std::pair{&on_fan, p3}}) {
        const auto [fn, count] = probe->force_at(p);
        ASSERT_EQ(count, 1) << "scale " << scale << " s " << s;
        ASSERT_NEAR(fn, ref, 1e-6 * ref) << "scale " << scale << " s " << s;
      }
    }
  }
}

// Around a 24-facet cylinder (convex facet edges) at fixed distance from the axis: one contact at
// every angle, with the Hertz force of the true closest distance to the faceted mid-surface.
TEST(Coupling, ConvexFacetEdgesOfTheCylinderGiveNoDoubleForce) {
  fem::CylinderMeshSpec spec{0.55, 0.01, 2.0, -1.0, 1400, 0.0, 0.0};
  const fem::TriangleMesh mesh = fem::make_cylinder_mesh(spec);
  const double h = 0.005, r = 0.05;
  StaticProbe probe(mesh, h, r, StructureSurface::Outward::radial);
  for (int k = 0; k < 720; ++k) {
    const double phi = 2 * M_PI * k / 720.0;
    // Over a facet's middle the mid-surface is 0.27·cos(π/24) from the axis: in contact everywhere.
    const double rc = 0.27 * std::cos(M_PI / 24) + h + r - 2e-4;
    const Vec3 x(rc * std::cos(phi), rc * std::sin(phi), 0.013);
    // Closest distance to the faceted surface, by brute force.
    double dmin = 1e9;
    for (const auto& t : mesh.triangles) {
      const auto cp =
          coupling::closest_point_on_triangle(x, mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]);
      dmin = std::min(dmin, (x - cp.point).norm());
    }
    const auto [fn, count] = probe.force_at(x);
    ASSERT_EQ(count, 1) << "angle " << phi;
    const double ref = hertz_plane(r, r + h - dmin);
    ASSERT_NEAR(fn, ref, 1e-6 * ref) << "angle " << phi;
  }
}

namespace {
struct Impact {
  double peak_force = 0, duration = 0, rebound = 0;
};
// A sphere dropped (no gravity) on a rigid triangulated plate at (x, y), measured as Chung & Ooi do.
Impact rigid_plate_impact(double x, double y) {
  const dem::Material al{"al", 2699.0, 70e9, 0.30, 1.0, 0.0, false, -5};
  const double R = 0.10, v = 0.2, h = 0.001;
  dem::DemSettings ds;
  ds.gravity = Vec3::Zero();
  dem::DemSystem sys({al, kRigid}, ds);
  sys.add_sphere(sphere(Vec3(x, y, R + h + 1e-6), R, 2699.0, Vec3(0, 0, -v)));
  const fem::TriangleMesh mesh = plate_mesh(20, 1.0);
  StructureSurface surf(mesh, std::vector<double>(mesh.triangles.size(), h), false,
                        StructureSurface::Outward::winding);
  coupling::StructureContacts sc(surf, sys.pair_table(), dem::ContactSettings{}, 1, Vec3::Zero());
  sys.set_external_contacts(&sc);
  sys.set_dt(3.5e-6);
  sys.initialize();
  Impact out;
  bool in = false;
  double t0 = 0, prev_gap = 1, prev_t = 0;
  for (int s = 0; s < 1000; ++s) {
    sys.step();
    const double gap = sys.particles().x[0].z() - (R + h);
    const double t = sys.time();
    if (!in && gap < 0) {
      in = true;
      t0 = prev_t + (t - prev_t) * prev_gap / (prev_gap - gap);
    } else if (in && gap >= 0) {
      out.duration = prev_t + (t - prev_t) * prev_gap / (prev_gap - gap) - t0;
      break;
    }
    out.peak_force = std::max(out.peak_force, sys.particles().f[0].norm());
    prev_gap = gap;
    prev_t = t;
  }
  out.rebound = sys.particles().v[0].z() / v;
  return out;
}
}  // namespace

// Chung & Ooi (2011) test 2 (aluminium sphere R = 0.1 m at 0.2 m/s on a rigid plane), against a
// triangulated rigid plate with the impact on a face, on an edge and on a vertex: peak force and
// contact duration within 1 % of the analytic rigid plane (11.37 kN, 731.6 µs).
TEST(Coupling, ChungOoiTest2OnTriangulatedPlate) {
  const double e_star = 70e9 / (1 - 0.09), m = 2699.0 * 4.0 / 3.0 * M_PI * 1e-3, R = 0.1, v = 0.2;
  const double dmax = std::pow(15 * m * v * v / (16 * e_star * std::sqrt(R)), 0.4);
  const double fmax = 4.0 / 3.0 * e_star * std::sqrt(R) * std::pow(dmax, 1.5), tc = 2.9432 * dmax / v;
  for (const auto& [x, y, where] :
       {std::tuple{0.513, 0.537, "face"}, std::tuple{0.525, 0.5, "edge"}, std::tuple{0.5, 0.5, "vertex"}}) {
    const Impact imp = rigid_plate_impact(x, y);
    std::printf("%s: peak %.5g N (%.5g), duration %.5g s (%.5g), rebound %.6f\n", where, imp.peak_force, fmax,
                imp.duration, tc, imp.rebound);
    EXPECT_NEAR(imp.peak_force, fmax, 0.01 * fmax) << where;
    EXPECT_NEAR(imp.duration, tc, 0.01 * tc) << where;
  }
}

namespace {
struct PlateRun {
  double energy_error = 0, momentum_error = 0, impulse = 0, mass_ratio = 0;
  int steps_per_contact = 0, substeps = 0;
};
// An elastic frictionless steel sphere (R = 10 mm, 0.0329 kg) hitting the centre of an undamped
// clamped steel plate (0.4 m square, t = 4 mm, 5.02 kg, 8×8 cells): sphere-to-plate mass ratio
// 0.0065; coupled through `substeps` DEM steps per structure step, 60 DEM steps per rigid-plane
// contact time.
// The structure of a run: the substeps and the model stepped at substeps·dt, chosen from the
// system (for the coupling limit), the plate's model and the DEM step.
using PlateStructure = std::function<std::pair<int, std::unique_ptr<coupling::StructureModel>>(
    const dem::DemSystem&, const fem::ShellModel&, double dt)>;

PlateRun sphere_on_plate(const PlateStructure& make_structure, bool damped = false) {
  const double R = 0.01, v = 0.5, t = 0.004, a = 0.4;
  dem::DemSettings ds;
  ds.gravity = Vec3::Zero();
  dem::Material ball{"ball", 7850.0, 2.1e11, 0.3, 1.0, 0.0, false, -5};
  dem::DemSystem sys({ball, kSteel}, ds);
  sys.add_sphere(
      sphere(Vec3(0.5 * a + 0.003, 0.5 * a + 0.002, R + 0.5 * t + 1e-5), R, 7850.0, Vec3(0, 0, -v)));
  ClampedPlate pl(sys, t, a);
  const double m_s = 7850.0 * 4.0 / 3.0 * M_PI * R * R * R;
  // Contact time of the sphere on a rigid plane at v: the DEM step gives ≥ 50 steps per contact.
  const double e_star = 1.0 / (2 * (1 - 0.09) / 2.1e11);
  const double tc = 2.9432 * std::pow(15 * m_s * v * v / (16 * e_star * std::sqrt(R)), 0.4) / v;
  const double dt = tc / 60.0;
  sys.set_dt(dt);
  sys.initialize();
  auto [substeps, structure] = make_structure(sys, pl.model, dt);
  coupling::CoupledStepper stepper(sys, pl.surf, pl.sc, *structure, substeps);
  auto total = [&]() {
    const dem::EnergyReport e = sys.energy();
    return e.kinetic + e.rotational + e.elastic + structure->energy();
  };
  const double e0 = total();
  const Vec3 p0 = sys.particles().v[0] * m_s;
  PlateRun out;
  int in_contact = 0;
  bool touched = false;
  for (int s = 0; s < 200000; ++s) {
    stepper.step();
    const bool c = !pl.sc.contacts().empty();
    in_contact += c;
    touched = touched || c;
    if (touched && !c && s % substeps == substeps - 1) break;
  }
  const dem::EnergyReport e = sys.energy();
  out.energy_error = damped ? (total() + e.dissipated + 0.0) : std::abs(total() - e0) / e0;
  const Vec3 dp = sys.particles().v[0] * m_s - p0;
  out.impulse = pl.sc.total_force_impulse().norm();
  out.momentum_error = (dp + pl.sc.total_force_impulse()).norm() / dp.norm();
  out.mass_ratio = m_s / (7850.0 * t * a * a);
  out.steps_per_contact = in_contact;
  out.substeps = substeps;
  return out;
}

// The shell plate (Newmark) at `substeps`, with Rayleigh damping ζ at 100 and 300 Hz.
PlateRun sphere_on_plate(int substeps, double plate_damping = 0.0) {
  return sphere_on_plate(
      [&](const dem::DemSystem&, const fem::ShellModel& model, double dt) {
        return std::make_pair(substeps, coupling::make_shell_structure(
                                            model, fem::rayleigh_damping(plate_damping, 100.0, 300.0),
                                            substeps * dt, coupling::Integrator::newmark, 0.0));
      },
      plate_damping > 0);
}
}  // namespace

// Momentum: the sphere's momentum change equals the impulse the structure received (within 1e-6).
// Energy: total energy error below 1 % at substeps = 1 (≥ 50 DEM steps per contact), falling as the
// substeps go to 1 (first order in Δt_s).
TEST(Coupling, SphereOnShellPlateMomentumAndEnergy) {
  double prev = 1e9;
  for (int n : {8, 4, 2, 1}) {
    const PlateRun r = sphere_on_plate(n);
    std::printf(
        "substeps %d: energy error %.4e, momentum error %.2e, %d steps in contact, sphere/plate mass %.4f\n",
        n, r.energy_error, r.momentum_error, r.steps_per_contact, r.mass_ratio);
    EXPECT_LT(r.momentum_error, 1e-6);
    EXPECT_LT(r.energy_error, prev * 1.05) << "the error must fall as substeps → 1";
    prev = r.energy_error;
    if (n == 1) {
      EXPECT_LT(r.energy_error, 0.01);
      EXPECT_GE(r.steps_per_contact, 50);
    }
  }
}

// With plate damping, the loss is accounted for: sphere energy + plate energy + contact dissipation
// + the plate's damping dissipation ∫vᵀCv dt stay at the initial energy within 1 %.
TEST(Coupling, DampedPlateDissipationAccountsForTheLoss) {
  const double R = 0.01, v = 0.5, t = 0.004, a = 0.4;
  dem::DemSettings ds;
  ds.gravity = Vec3::Zero();
  dem::Material ball{"ball", 7850.0, 2.1e11, 0.3, 0.6, 0.0, false, -5};
  dem::Material plate{"steel", 7850.0, 2.1e11, 0.3, 0.6, 0.0, false, -5};
  dem::DemSystem sys({ball, plate}, ds);
  sys.add_sphere(sphere(Vec3(0.203, 0.202, R + 0.5 * t + 1e-5), R, 7850.0, Vec3(0, 0, -v)));
  ClampedPlate pl(sys, t, a);
  const double dt = 1e-6;
  sys.set_dt(dt);
  sys.initialize();
  const fem::Rayleigh ray = fem::rayleigh_damping(0.05, 100.0, 400.0);
  auto structure = coupling::make_shell_structure(pl.model, ray, dt, coupling::Integrator::newmark, 0.0);
  coupling::CoupledStepper stepper(sys, pl.surf, pl.sc, *structure, 1);
  const Eigen::SparseMatrix<double> C =
      ray.mass_factor * pl.model.mass() + ray.stiffness_factor * pl.model.stiffness();
  // Newmark's (trapezoidal) energy balance dissipates Δt·v̄ᵀCv̄ per step, v̄ the mean of the step's
  // end velocities.
  const double e0 = sys.energy().kinetic;
  double damping = 0;
  Eigen::VectorXd v_prev = pl.model.restrict_to_free(structure->velocity());
  for (int s = 0; s < 18000; ++s) {
    stepper.step();
    const Eigen::VectorXd v_now = pl.model.restrict_to_free(structure->velocity());
    const Eigen::VectorXd vm = 0.5 * (v_now + v_prev);
    damping += dt * vm.dot(C * vm);
    v_prev = v_now;
  }
  const dem::EnergyReport e = sys.energy();
  const double balance = e.kinetic + e.rotational + e.elastic + e.dissipated + structure->energy() + damping;
  std::printf(
      "damped plate: E0 %.6e, sphere %.3e, plate %.3e, contact loss %.3e, plate damping %.3e, residual %.2e\n",
      e0, e.kinetic + e.rotational, structure->energy(), e.dissipated, damping, (balance - e0) / e0);
  EXPECT_GT(damping, 0.01 * e0);
  EXPECT_NEAR(balance, e0, 0.01 * e0);
}

// A sphere resting under gravity over a node of a damped clamped plate (the plate weightless: gravity
// acts on the sphere only): the settled deflection equals the FEM solution for the point load m·g at
// that node within 1 %.
TEST(Coupling, SettledSphereDeflectsThePlateAsAPointLoad) {
  const double R = 0.02, t = 0.004, a = 0.4;
  dem::DemSettings ds;
  ds.gravity = Vec3(0, 0, -9.81);
  dem::Material ball{"ball", 7850.0, 2.1e11, 0.3, 0.3, 0.3, false, -5};
  dem::Material plate{"steel", 7850.0, 2.1e11, 0.3, 0.3, 0.3, false, -5};
  dem::DemSystem sys({ball, plate}, ds);
  const Vec3 node(0.2, 0.2, 0.0);  // the centre node of the 8×8 plate
  sys.add_sphere(sphere(node + Vec3(0, 0, R + 0.5 * t), R, 7850.0));
  ClampedPlate pl(sys, t, a);
  const double dt = 5e-6;
  sys.set_dt(dt);
  sys.initialize();
  auto structure = coupling::make_shell_structure(pl.model, fem::rayleigh_damping(0.3, 50.0, 500.0), 5 * dt,
                                                  coupling::Integrator::newmark, 0.0);
  coupling::CoupledStepper stepper(sys, pl.surf, pl.sc, *structure, 5);
  for (int s = 0; s < 20000; ++s) stepper.step();
  int centre = -1;
  for (int k = 0; k < int(pl.model.mesh().nodes.size()); ++k)
    if ((pl.model.mesh().nodes[k] - node).norm() < 1e-12) centre = k;
  const double w = structure->displacement()(6 * centre + 2);
  const double m = 7850.0 * 4.0 / 3.0 * M_PI * R * R * R;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(pl.model.n_dof());
  f(6 * centre + 2) = -m * 9.81;
  const Eigen::VectorXd u =
      pl.model.expand_to_full(fem::StaticSolver(pl.model.stiffness()).solve(pl.model.restrict_to_free(f)));
  std::printf("settled: w = %.6e m, point-load FEM %.6e m, sphere speed %.2e m/s\n", w, u(6 * centre + 2),
              sys.particles().v[0].norm());
  EXPECT_NEAR(w, u(6 * centre + 2), 0.01 * std::abs(u(6 * centre + 2)));
}

namespace {
struct PileHit {
  double impulse = 0, peak = 0;
};
// One ice sphere hitting a stiff steel pile (outer diameter 0.55 m, wall 0.05 m, 2 m, clamped base) at
// 1 m/s, with the rigid, modal (12 modes) or shell model.
PileHit pile_hit(const std::string& model_kind) {
  const double R = 0.05, v = 1.0;
  dem::DemSettings ds;
  ds.gravity = Vec3::Zero();
  dem::Material ice{"ice", 910.0, 1e9, 0.33, 0.5, 0.2, false, -5};
  dem::Material steel = kSteel;
  steel.restitution = 0.5;
  steel.friction = 0.2;
  dem::DemSystem sys({ice, steel}, ds);
  sys.add_sphere(sphere(Vec3(-(0.275 + R + 1e-4), 0.01, 0.3), R, 910.0, Vec3(v, 0, 0)));
  fem::CylinderMeshSpec spec{0.55, 0.05, 2.0, -1.0, 1400, 0.0, 0.0};
  fem::ShellModel model(fem::make_cylinder_mesh(spec), 0.05, fem::ShellMaterial{2.1e11, 0.3, 7850.0});
  for (int n : model.mesh().group("base")->nodes) model.fix_all(n);
  model.assemble(fem::MassKind::consistent);
  StructureSurface surf(model.mesh(), std::vector<double>(model.mesh().triangles.size(), 0.025), false);
  coupling::StructureContacts sc(surf, sys.pair_table(), dem::ContactSettings{}, 1, Vec3(0, 0, -1));
  sys.set_external_contacts(&sc);
  const double dt = 2e-6;
  const int n = 5;
  sys.set_dt(dt);
  sys.initialize();
  std::unique_ptr<coupling::StructureModel> s;
  if (model_kind == "rigid") {
    s = coupling::make_rigid_structure(int(model.mesh().nodes.size()));
  } else if (model_kind == "modal") {
    const fem::Modes modes = fem::lowest_modes(model.stiffness(), model.mass(), 12);
    s = coupling::make_modal_structure(model, modes, Eigen::VectorXd::Constant(12, 0.02), n * dt, true);
  } else {
    s = coupling::make_shell_structure(model, fem::Rayleigh{}, n * dt, coupling::Integrator::newmark, 0.0);
  }
  coupling::CoupledStepper stepper(sys, surf, sc, *s, n);
  PileHit out;
  for (int k = 0; k < 4000; ++k) {
    stepper.step();
    for (const auto& c : sc.contacts()) out.peak = std::max(out.peak, c.normal_force);
  }
  out.impulse = sc.total_force_impulse().norm();
  return out;
}
}  // namespace

TEST(Coupling, RigidModalAndShellAgreeOnAStiffPile) {
  const PileHit r = pile_hit("rigid"), m = pile_hit("modal"), s = pile_hit("shell");
  std::printf("pile: impulse rigid %.6e modal %.6e shell %.6e N·s; peak %.5e %.5e %.5e N\n", r.impulse,
              m.impulse, s.impulse, r.peak, m.peak, s.peak);
  ASSERT_GT(r.impulse, 0.0);
  EXPECT_NEAR(m.impulse, r.impulse, 0.02 * r.impulse);
  EXPECT_NEAR(s.impulse, r.impulse, 0.02 * r.impulse);
  EXPECT_NEAR(m.peak, r.peak, 0.02 * r.peak);
  EXPECT_NEAR(s.peak, r.peak, 0.02 * r.peak);
}

// Mass-normalized modes give Φ·Φᵀ = M⁻¹ over all modes; with a lumped (diagonal) M every node's
// Σ_i φ_i(n, d)² is 1/m_n, so the modal nodal mass of the complete set is the lumped nodal mass
// (to round-off), and any truncated set only raises it (the sums lose non-negative terms). This is
// the mass the modal model's coupling limit uses (docs/physics-choices.md §32).
TEST(Coupling, ModalNodalMassIsTheLumpedMassWithEveryMode) {
  const fem::ShellModel m = clamped_plate_model(0.01, 1.0);
  const Eigen::MatrixXd K(m.stiffness()), M(m.mass());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
  ASSERT_EQ(eig.info(), Eigen::Success);
  fem::Modes all{eig.eigenvalues(), eig.eigenvectors()};
  const Eigen::VectorXd full = coupling::modal_nodal_mass(m, all);
  const Eigen::VectorXd& lumped = m.lumped_nodal_mass();
  int free_nodes = 0;
  for (Eigen::Index n = 0; n < full.size(); ++n) {
    if (std::isinf(full(n))) continue;  // a clamped node: the modes do not move it
    ++free_nodes;
    EXPECT_NEAR(full(n), lumped(n), 1e-9 * lumped(n)) << "node " << n;
  }
  EXPECT_EQ(free_nodes, 49);  // the 7×7 inner nodes of the 8×8 plate
  fem::Modes six{eig.eigenvalues().head(6), eig.eigenvectors().leftCols(6)};
  const Eigen::VectorXd part = coupling::modal_nodal_mass(m, six);
  double smallest_ratio = 1e300;
  for (Eigen::Index n = 0; n < full.size(); ++n) {
    if (std::isinf(full(n))) continue;
    EXPECT_GE(part(n), full(n) * (1.0 - 1e-12));
    smallest_ratio = std::min(smallest_ratio, part(n) / full(n));
  }
  std::printf("six modes: the lightest modal nodal mass is %.3g x the lumped\n", smallest_ratio);
  EXPECT_GT(smallest_ratio, 1.5);
}

// The modal model (six modes, no static correction, undamped) under the steel sphere of
// SphereOnShellPlateMomentumAndEnergy (60 DEM steps per contact). Its modal nodal mass gives a
// stability limit 5× the lumped-mass one, longer than a third of the contact: there the energy of
// sphere + modes after the impact is off by 10 % (fewer than two structure steps per contact), so the
// limit also keeps 8 structure steps per contact half period (docs/physics-choices.md §32). At that
// guarded limit: momentum balance to 1e-6 and energy within 1 %.
TEST(Coupling, ModalPlateIsStableAtItsModalCouplingLimit) {
  const double v = 0.5;
  double ratio = 0.0;
  // substeps < 0: the guarded modal limit; otherwise as given.
  auto modal = [&](int fixed_substeps) {
    return [&ratio, fixed_substeps, v](const dem::DemSystem& sys, const fem::ShellModel& model, double dt) {
      const Eigen::MatrixXd K(model.stiffness()), M(model.mass());
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
      const fem::Modes six{eig.eigenvalues().head(6), eig.eigenvectors().leftCols(6)};
      const Eigen::VectorXd m_modal = coupling::modal_nodal_mass(model, six);
      auto limit = [&](const Eigen::VectorXd& m, int per_contact) {
        return coupling::coupling_step_limit(m, sys.particles(), sys.pair_table(), dem::ContactSettings{}, 1,
                                             v, per_contact);
      };
      ratio = limit(m_modal, 0) / limit(model.lumped_nodal_mass(), 0);
      const int substeps =
          fixed_substeps > 0
              ? fixed_substeps
              : std::max(1, int(std::floor(limit(m_modal, coupling::kModalStepsPerContact) / dt)));
      return std::make_pair(substeps, coupling::make_modal_structure(model, six, Eigen::VectorXd::Zero(6),
                                                                     substeps * dt, false));
    };
  };
  const PlateRun coarse = sphere_on_plate(modal(32));
  const PlateRun guarded = sphere_on_plate(modal(-1));
  std::printf(
      "modal stability limit %.3g x the lumped one; guarded: %d substeps, energy error %.3e; %d substeps: %.3e\n",
      ratio, guarded.substeps, guarded.energy_error, coarse.substeps, coarse.energy_error);
  EXPECT_GT(ratio, 1.5);
  EXPECT_GT(guarded.substeps, 1);
  EXPECT_LT(guarded.momentum_error, 1e-6);
  EXPECT_LT(guarded.energy_error, 0.01);
  EXPECT_GT(coarse.energy_error, 0.05)
      << "two structure steps per contact should be visibly wrong (the guard's reason)";
}
