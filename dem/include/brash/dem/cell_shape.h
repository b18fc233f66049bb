#pragma once
// What a lattice sphere stands for (docs/design/PHYSICS.md §1 "Represented volume"; docs/ice-bodies.md
// "Hexagonal packing"): a free sphere, one cell of a simple-cubic lattice (a cube of edge 2R) or one
// cell of a hexagonal sheet (a hexagonal prism of height 2R whose hexagon has inradius R: its six
// neighbours in the layer sit 2R away at 60° steps). The code is ParticleStore::lattice.
//
// Faces, in the cell's own frame (bit k of a face mask is face k):
//   cube:      0 +x, 1 −x, 2 +y, 3 −y, 4 +z, 5 −z;
//   hexagonal: 0–5 the sides with normals at k·60° from +x, 6 +z, 7 −z.
#include <cmath>
#include <cstdint>

#include "brash/dem/types.h"

namespace brash::dem {

enum CellShape : std::uint8_t { kSphereCell = 0, kCubeCell = 1, kHexCell = 2 };

// The cell's base area A_c (its volume over its height 2R): (2R)² for a cube, 2√3·R² = (√3/2)·(2R)²
// for the hexagonal prism. Also the area a cell fronts when it crushes (a free sphere: (2R)²).
inline double cell_base_area(std::uint8_t shape, double R) {
  return shape == kHexCell ? 2.0 * std::sqrt(3.0) * R * R : 4.0 * R * R;
}
// The cell's volume A_c·2R.
inline double cell_volume(std::uint8_t shape, double R) { return cell_base_area(shape, R) * 2.0 * R; }
// The area of one side face: (2R)² for a cube; (2R/√3)·2R for the hexagonal prism (side 2R/√3).
inline double cell_side_area(std::uint8_t shape, double R) {
  return shape == kHexCell ? 4.0 * R * R / std::sqrt(3.0) : 4.0 * R * R;
}
// The moment of inertia used for the cell about any axis (the store keeps one per sphere): the cube's
// (2/3)·m·R² is exact about every axis; the hexagonal prism's principal moments are (11/18)·m·R² about
// axes in its base and (5/9)·m·R² about z, and their mean (16/27)·m·R² is used.
inline double cell_inertia_factor(std::uint8_t shape) { return shape == kHexCell ? 16.0 / 27.0 : 2.0 / 3.0; }
inline int face_count(std::uint8_t shape) { return shape == kHexCell ? 8 : 6; }
// The faces come in opposite pairs; pair p's first face: 2p (cube), p for the sides and 6 for the
// top (hexagonal). opposite_face gives the other.
inline int face_pair_count(std::uint8_t shape) { return face_count(shape) / 2; }
inline int pair_face(std::uint8_t shape, int p) { return shape == kHexCell ? (p < 3 ? p : 6) : 2 * p; }

// The face a direction d (in the cell's frame) passes through.
inline int face_of_direction(std::uint8_t shape, const Vec3& d) {
  if (shape == kHexCell) {
    if (std::abs(d.z()) > std::hypot(d.x(), d.y())) return d.z() > 0.0 ? 6 : 7;
    const double sector = std::round(std::atan2(d.y(), d.x()) / (M_PI / 3.0));
    return (int(sector) + 6) % 6;
  }
  int axis = 0;
  if (std::abs(d.y()) > std::abs(d[axis])) axis = 1;
  if (std::abs(d.z()) > std::abs(d[axis])) axis = 2;
  return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}
inline int opposite_face(std::uint8_t shape, int face) {
  if (shape == kHexCell) return face >= 6 ? 13 - face : (face + 3) % 6;
  return face ^ 1;
}
// The outward normal of face k in the cell's frame.
inline Vec3 face_normal(std::uint8_t shape, int face) {
  if (shape == kHexCell) {
    if (face >= 6) return Vec3(0.0, 0.0, face == 6 ? 1.0 : -1.0);
    const double a = face * (M_PI / 3.0);
    return Vec3(std::cos(a), std::sin(a), 0.0);
  }
  Vec3 n = Vec3::Zero();
  n[face / 2] = (face & 1) ? -1.0 : 1.0;
  return n;
}

}  // namespace brash::dem
