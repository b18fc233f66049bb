#pragma once
// Analytic plane walls. The normal points into the particles' side. A wall with a velocity moves
// rigidly, without turning: its point is origin + velocity·t (a plate pushing a field's edge).
#include "brash/dem/types.h"

namespace brash::dem {

struct Wall {
  Vec3 point = Vec3::Zero();    // where the wall is now (origin + velocity·t)
  Vec3 normal = Vec3::UnitZ();  // unit
  int material = 0;
  Vec3 velocity = Vec3::Zero();  // m/s; zero: immovable
  Vec3 origin = Vec3::Zero();    // the point at t = 0

  double distance(const Vec3& x) const { return (x - point).dot(normal); }
  bool moving() const { return velocity.squaredNorm() > 0.0; }
};

}  // namespace brash::dem
