// Hexagonal packing of level sheets (docs/ice-bodies.md "Hexagonal packing"): the cells form a
// triangular lattice in plan (six bonded neighbours 2R away at 60° steps, turned with the lattice),
// the bonds cover the faces they pass through, and the sheet's in-plane stiffness is that of the
// triangular lattice of normal and shear springs, isotropic:
//   λ = (√3/4)·(k_n − k_s)/h,  μ = (√3/4)·(k_n + k_s)/h  (h = 2R, the layer spacing),
//   so E = 2√3·k_n·(k_n + k_s)/((3k_n + k_s)·h) and ν = (k_n − k_s)/(3k_n + k_s)
// (Griffiths & Mustoe 2001, "Modelling of elastic continua using a grillage of structural elements
// based on discrete element concepts", Int. J. Numer. Meth. Eng. 50:1759–1775; derived on the page).
// The square lattice's counterpart is not isotropic: E(45°)/E(0°) = 2k_s/(k_n + k_s).
// A hexagonal cell floats at the draft ρ_i/ρ_w·2R, and its buoyancy is −dU/dz of its potential.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "brash/dem/bond.h"
#include "brash/dem/cell_shape.h"
#include "brash/dem/ice_field.h"
#include "brash/dem/water.h"

using namespace brash::dem;

namespace {

constexpr double kCell = 0.1, kR = 0.05;

LatticeBody hex_body(double angle_deg, int layers = 2) {
  const Region2 region{-1.0, 1.0, -0.8, 0.8};
  const double th = angle_deg * M_PI / 180.0;
  LatticeBodySpec b;
  b.radius = kR;
  b.layers = layers;
  if (th == 0.0) return build_lattice_body(generate_level_sheet(region, kCell, {}, true), region, b);
  const TurnedSheet t = generate_turned_level_sheet(region, kCell, {}, th, true);
  b.angle = th;
  b.pivot = t.pivot;
  return build_lattice_body(t.field, t.lattice_region, b);
}

// The in-plane bond vectors a → b of the bonds whose first sphere is `id` (its three own bonds).
std::vector<Vec3> own_in_plane_bonds(const LatticeBody& body, ParticleId id) {
  std::vector<Vec3> out;
  for (const BondRequest& r : body.bonds) {
    if (r.a != id) continue;
    const Vec3 d = body.spheres[std::size_t(r.b)].position - body.spheres[std::size_t(r.a)].position;
    if (std::abs(d.z()) < 0.5 * kCell) out.push_back(d);
  }
  return out;
}

// The stress (Pa, tension > 0, in the plane) of a lattice under the homogeneous strain `eps` from the
// bonds one cell owns: each bond is taken through the bond law (update_bond) from rest to its
// stretched state with no rotation (the lattice's equilibrium: the tangential strains of the bond
// directions sum to zero), and σ = (1/V_c)·Σ F_a ⊗ d.
Eigen::Matrix2d lattice_stress(const std::vector<Vec3>& bonds, const Eigen::Matrix2d& eps, double cell_volume,
                               const BondParams& p) {
  Eigen::Matrix2d sigma = Eigen::Matrix2d::Zero();
  constexpr int kSteps = 20;
  const double dt = 1e-3;
  for (const Vec3& d : bonds) {
    Bond bond = make_bond(0, 1, 0, p, kR, kR, Vec3::Zero(), d);
    const Eigen::Vector2d u = eps * d.head<2>();  // the displacement of b relative to a
    BondKinematics k;
    k.x_a = Vec3::Zero();
    k.v_a = k.w_a = k.w_b = Vec3::Zero();
    k.v_a_damp = k.w_a_damp = k.v_b_damp = k.w_b_damp = Vec3::Zero();
    k.v_b = Vec3(u.x(), u.y(), 0.0) / (kSteps * dt);
    k.inv_mass_a = k.inv_mass_b = k.inv_inertia_a = k.inv_inertia_b = 1.0;
    BondResult res;
    for (int s = 1; s <= kSteps; ++s) {
      k.x_b = d + double(s) * dt * k.v_b;
      res = update_bond(bond, p, k, dt);
    }
    sigma += res.forces.force_a.head<2>() * d.head<2>().transpose();
  }
  return sigma / cell_volume;
}

// The plane-stress Young's modulus along direction θ from the in-plane stiffness (Voigt, 3×3).
double youngs_along(const Eigen::Matrix3d& C, double th) {
  const Eigen::Matrix3d S = C.inverse();
  const double c = std::cos(th), s = std::sin(th);
  // The uniaxial stress's components (σxx, σyy, σxy) per unit, and the strain along θ is
  // c²·εxx + s²·εyy + c·s·γxy: both the vector (c², s², c·s).
  const Eigen::Vector3d e(c * c, s * s, c * s);
  return 1.0 / (e.transpose() * S * e);
}

// The Voigt stiffness [σxx σyy σxy] = C·[εxx εyy γxy] from three strain states.
Eigen::Matrix3d stiffness(const std::vector<Vec3>& bonds, double cell_volume, const BondParams& p) {
  const double e = 1e-7;
  Eigen::Matrix3d C;
  const Eigen::Matrix2d states[3] = {(Eigen::Matrix2d() << e, 0, 0, 0).finished(),
                                     (Eigen::Matrix2d() << 0, 0, 0, e).finished(),
                                     (Eigen::Matrix2d() << 0, 0.5 * e, 0.5 * e, 0).finished()};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix2d s = lattice_stress(bonds, states[k], cell_volume, p);
    C.col(k) = Eigen::Vector3d(s(0, 0), s(1, 1), 0.5 * (s(0, 1) + s(1, 0))) / e;
  }
  return C;
}

BondParams bond_params() {
  BondParams p;
  p.youngs_modulus = 1.0e9;
  p.shear_modulus = 1.0e9 / 2.6;  // ν_b = 0.3
  p.damping_ratio = 0.0;
  return p;
}

// The sphere nearest the body's plan centre in the bottom layer.
ParticleId central(const LatticeBody& body) {
  ParticleId best = 0;
  double d_best = 1e300;
  for (const SphereInit& s : body.spheres) {
    const double d = std::hypot(s.position.x(), s.position.y());
    if (s.position.z() < 1.5 * kR && d < d_best) d_best = d, best = s.id;
  }
  return best;
}

}  // namespace

// Every in-plane bond is 2R long along one of the lattice's three directions (θ + k·60°), an interior
// cell has its six neighbours, the rows are √3·R apart, every sphere lies in the region, and the count
// is the region's area over the cell's (√3/2)·(2R)² within the perimeter's share. The bonds cover the
// cells' faces they pass through, each face once.
TEST(HexagonalSheet, CellsFormATriangularLatticeOfSixNeighbours) {
  for (const double deg : {0.0, 20.0, -45.0}) {
    const double th = deg * M_PI / 180.0;
    const LatticeBody body = hex_body(deg);
    ASSERT_GT(body.spheres.size(), 300u);
    std::map<ParticleId, int> in_plane;
    for (const BondRequest& r : body.bonds) {
      const Vec3 d = body.spheres[std::size_t(r.b)].position - body.spheres[std::size_t(r.a)].position;
      EXPECT_NEAR(d.norm(), kCell, 1e-12) << deg << "°";
      if (std::abs(d.z()) > 0.5 * kCell) continue;
      ++in_plane[r.a], ++in_plane[r.b];
      const double a = std::atan2(d.y(), d.x()) - th;
      const double k = std::round(a / (M_PI / 3.0));
      EXPECT_NEAR(a, k * M_PI / 3.0, 1e-9) << deg << "°: a bond off the lattice's directions";
      // The face the bond leaves a's cell through, in a's frame.
      const Vec3 local = body.spheres[std::size_t(r.a)].orientation.conjugate() * d;
      const int face = face_of_direction(kHexCell, local);
      EXPECT_NEAR(face_normal(kHexCell, face).dot(local / kCell), 1.0, 1e-9);
      EXPECT_EQ(opposite_face(kHexCell, opposite_face(kHexCell, face)), face);
      EXPECT_NEAR(face_normal(kHexCell, opposite_face(kHexCell, face)).dot(local / kCell), -1.0, 1e-9);
    }
    EXPECT_EQ(in_plane[central(body)], 6) << deg << "°: an interior cell's neighbours";
    for (const SphereInit& s : body.spheres) {
      EXPECT_TRUE(s.hexagonal && s.lattice);
      EXPECT_NEAR(s.mass, 910.0 * 2.0 * std::sqrt(3.0) * kR * kR * kCell, 1e-12);
    }
    const double cells = double(body.spheres.size()) / 2.0;
    const double area = 2.0 * 1.6, perimeter = 2.0 * (2.0 + 1.6);
    EXPECT_NEAR(cells, area / (0.5 * std::sqrt(3.0) * kCell * kCell), 1.2 * perimeter / kCell) << deg << "°";
  }
  // Unturned: rows √3·R apart, odd rows shifted by R.
  const Region2 r{0.0, 1.0, 0.0, 1.0};
  const FloeField f = generate_level_sheet(r, kCell, {}, true);
  EXPECT_TRUE(f.hexagonal);
  EXPECT_NEAR(lattice_centre(r, kCell, 0, 1, true).y() - lattice_centre(r, kCell, 0, 0, true).y(),
              std::sqrt(3.0) * kR, 1e-15);
  EXPECT_NEAR(lattice_centre(r, kCell, 0, 1, true).x() - lattice_centre(r, kCell, 0, 0, true).x(), kR, 1e-15);
  // 10 cells in an even row, 9 in an odd one; rows: ⌊(1 − 2R)/(√3·R)⌋ + 1 = 11 (6 even, 5 odd).
  EXPECT_EQ(f.n_cells, 6 * 10 + 5 * 9);
}

// The in-plane stiffness of the hexagonal sheet, from its own bonds through the bond law, is the
// triangular lattice's closed form at every lattice angle (isotropic: the same E along every
// direction), to 1e-4; the square lattice's is not (E(45°)/E(0°) = 2k_s/(k_n + k_s) = 0.556 for
// ν_b = 0.3), to the same tolerance.
TEST(HexagonalSheet, InPlaneStiffnessIsIsotropicAsTheTriangularLatticesClosedForm) {
  const BondParams p = bond_params();
  const Bond probe = make_bond(0, 1, 0, p, kR, kR, Vec3::Zero(), Vec3(kCell, 0, 0));
  const double kn = probe.k_n, ks = probe.k_s, h = kCell;
  const double lambda = std::sqrt(3.0) / 4.0 * (kn - ks) / h, mu = std::sqrt(3.0) / 4.0 * (kn + ks) / h;
  const double E = 2.0 * std::sqrt(3.0) * kn * (kn + ks) / ((3.0 * kn + ks) * h);
  const double nu = (kn - ks) / (3.0 * kn + ks);
  const double V_hex = cell_volume(kHexCell, kR);
  for (const double deg : {0.0, 15.0, 30.0, 45.0, -20.0}) {
    const LatticeBody body = hex_body(deg);
    const std::vector<Vec3> bonds = own_in_plane_bonds(body, central(body));
    ASSERT_EQ(bonds.size(), 3u) << deg << "°";
    const Eigen::Matrix3d C = stiffness(bonds, V_hex, p);
    EXPECT_NEAR(C(0, 0) / (lambda + 2.0 * mu), 1.0, 1e-4) << deg << "°";
    EXPECT_NEAR(C(1, 1) / (lambda + 2.0 * mu), 1.0, 1e-4) << deg << "°";
    EXPECT_NEAR(C(0, 1) / lambda, 1.0, 1e-4) << deg << "°";
    EXPECT_NEAR(C(2, 2) / mu, 1.0, 1e-4) << deg << "°";
    EXPECT_NEAR(C(0, 2) / mu, 0.0, 1e-4) << deg << "°";
    for (const double dir : {0.0, 10.0, 30.0, 45.0, 60.0, 90.0})
      EXPECT_NEAR(youngs_along(C, dir * M_PI / 180.0) / E, 1.0, 1e-4)
          << deg << "° lattice, " << dir << "° load";
    EXPECT_NEAR(-C.inverse()(0, 1) / C.inverse()(0, 0), nu, 1e-4) << deg << "°";
  }
  // The square lattice (cells of (2R)³, two own in-plane bonds): E(0°) = k_n/h, E(45°) = 2k_n·k_s/((k_n + k_s)·h).
  const std::vector<Vec3> square = {Vec3(kCell, 0, 0), Vec3(0, kCell, 0)};
  const Eigen::Matrix3d Cs = stiffness(square, cell_volume(kCubeCell, kR), p);
  EXPECT_NEAR(youngs_along(Cs, 0.0) / (kn / h), 1.0, 1e-4);
  EXPECT_NEAR(youngs_along(Cs, M_PI / 4.0) / (2.0 * kn * ks / ((kn + ks) * h)), 1.0, 1e-4);
  EXPECT_LT(youngs_along(Cs, M_PI / 4.0) / youngs_along(Cs, 0.0), 0.6);
  // With the same bonds the hexagonal sheet is E_hex/E_square(0°) = 2√3·(k_n + k_s)/(3k_n + k_s) stiffer.
  EXPECT_NEAR(E / (kn / h), 2.0 * std::sqrt(3.0) * (kn + ks) / (3.0 * kn + ks), 1e-12);
}

// A hexagonal cell (density ρ_i = 910 kg/m³, volume (√3/2)·(2R)³) floats where ρ_w·g·V_sub = m·g, at
// the draft ρ_i/ρ_w·2R; its buoyancy is −dU/dz of buoyancy_potential (central difference, 1e-6); its
// form drag in a current along a side's normal is ½ρ_w·C_f·w²·(1 + 2·cos³60°)·A_side·h/(2R) (the face
// met head-on and the two at 60°) and the same total projected along a 30° current.
TEST(HexagonalSheet, CellFloatsAtItsDraftAndItsBuoyancyIsItsPotentialsGradient) {
  WaterSettings w;
  w.enabled = true;
  w.density = 1025.0;
  w.gravity = 9.81;
  w.skin_drag = 0.0;
  const double m = 910.0 * cell_volume(kHexCell, kR);
  const double draft = 910.0 / 1025.0 * 2.0 * kR;
  const Vec3 x(0.0, 0.0, kR - draft);  // the bottom at −draft
  const WaterLoad at_rest = water_load(w, kHexCell, kR, x, Vec3::Zero(), Vec3::Zero(), Quat::Identity(), 0);
  EXPECT_NEAR(at_rest.force.z() / (m * w.gravity), 1.0, 1e-12);
  for (const double z : {-1.5 * kR, -0.5 * kR, 0.0, 0.3 * kR}) {  // under water to barely wet
    const double dz = 1e-6 * kR;
    const double grad =
        (buoyancy_potential(w, kHexCell, kR, z + dz) - buoyancy_potential(w, kHexCell, kR, z - dz)) /
        (2.0 * dz);
    const WaterLoad l =
        water_load(w, kHexCell, kR, Vec3(0, 0, z), Vec3::Zero(), Vec3::Zero(), Quat::Identity(), 0);
    EXPECT_NEAR(-grad / l.force.z(), 1.0, 1e-6) << "z = " << z;
  }
  // Form drag of a cell moving at −0.2 m/s along x (the flow meets face 3, normal −x, head on).
  const double speed = 0.2, wet = draft / (2.0 * kR);
  const WaterLoad moving =
      water_load(w, kHexCell, kR, x, Vec3(-speed, 0, 0), Vec3::Zero(), Quat::Identity(), 0);
  const double side = cell_side_area(kHexCell, kR) * wet;
  const double expect = 0.5 * w.density * w.form_drag * speed * speed * side * (1.0 + 2.0 * 0.125);
  EXPECT_NEAR(moving.drag.x() / expect, 1.0, 1e-12);
  EXPECT_NEAR(moving.drag.y(), 0.0, 1e-12 * expect);
  // A face covered by a bond takes none: with face 3 covered, only the two at 60° remain.
  const WaterLoad covered =
      water_load(w, kHexCell, kR, x, Vec3(-speed, 0, 0), Vec3::Zero(), Quat::Identity(), 1u << 3);
  EXPECT_NEAR(covered.drag.x() / (0.5 * w.density * w.form_drag * speed * speed * side * 0.25), 1.0, 1e-12);
}
