#pragma once
// Water on particles (docs/design/PHYSICS.md §1.3): buoyancy, drag on the relative velocity w = u − v, rotational
// drag and added mass, for free spheres and for lattice spheres (which stand for one cell of a
// simple-cubic lattice or of a hexagonal sheet, a prism of height 2R; cell_shape.h). `cell` is the
// particle's CellShape (kSphereCell: a free sphere).
#include <cmath>
#include <cstdint>

#include "brash/dem/cell_shape.h"
#include "brash/dem/types.h"

namespace brash::dem {

struct WaterSettings {
  bool enabled = false;
  double density = 1025.0;       // ρ_w, kg/m³
  double level = 0.0;            // z_w, m
  double gravity = 9.81;         // |g|, m/s² (buoyancy = ρ_w·g·V_sub)
  Vec3 current = Vec3::Zero();   // u, m/s
  double drag = 0.5;             // C_d, free spheres
  double rotational_drag = 0.0;  // C_ω
  double form_drag = 1.0;        // C_f, lattice spheres, exposed faces
  double skin_drag = 0.005;      // C_s, lattice spheres, exposed bottom faces
  double added_mass = 0.0;       // C_a on ρ_w·V_sub
};

struct WaterLoad {
  Vec3 force = Vec3::Zero();  // buoyancy + drag
  Vec3 drag = Vec3::Zero();   // the drag part of `force`
  Vec3 torque = Vec3::Zero();
  double submerged_volume = 0.0;  // m³
  double added_mass = 0.0;        // kg
};

// Submerged depth h = clamp(z_w − (z − R), 0, 2R).
inline double submerged_depth(const WaterSettings& w, double z, double radius) {
  const double h = w.level - (z - radius);
  return h < 0.0 ? 0.0 : (h > 2.0 * radius ? 2.0 * radius : h);
}

// Submerged volume: the spherical cap π·h²·(3R − h)/3, or the cell's prism A_c·h (cell_shape.h).
double submerged_volume(std::uint8_t cell, double radius, double h);
// The submerged part of a free sphere's cross-section (circular segment of depth h).
double segment_area(double radius, double h);
// Buoyancy potential U(z) with F_z = −dU/dz = ρ_w·g·V_sub, zero for a particle clear of the water.
double buoyancy_potential(const WaterSettings& w, std::uint8_t cell, double radius, double z);

// The water's load on one particle at position x, velocity v, angular velocity ω, orientation q
// (lattice cells: faces rotate with q; bit k of `bonded_faces` set = face k is covered by a bonded
// neighbour and gets no form drag).
WaterLoad water_load(const WaterSettings& w, std::uint8_t cell, double radius, const Vec3& x, const Vec3& v,
                     const Vec3& omega, const Quat& q, std::uint8_t bonded_faces);

}  // namespace brash::dem
