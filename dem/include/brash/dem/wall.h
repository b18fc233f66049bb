#pragma once
// Immovable analytic plane walls. The normal points into the particles' side.
#include "brash/dem/types.h"

namespace brash::dem {

struct Wall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  int material = 0;

  double distance(const Vec3& x) const { return (x - point).dot(normal); }
};

}  // namespace brash::dem
