#pragma once
// Closest point on a triangle to a point, with the feature (face, edge or vertex region) it lies
// in (Ericson, Real-Time Collision Detection, 2005, §5.1.5), and the barycentric coordinates of the
// closest point — the weights of the load transfer (docs/design/PHYSICS.md §3).
#include <Eigen/Core>
#include <array>

namespace brash::coupling {

using Vec3 = Eigen::Vector3d;

enum class Feature { face, edge, vertex };

struct ClosestPoint {
  Vec3 point;                    // q
  std::array<double, 3> bary{};  // L_a, Σ = 1, q = Σ L_a x_a
  Feature feature = Feature::face;
  int index = 0;  // edge k joins corners k and (k+1)%3; vertex k is corner k
};

ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace brash::coupling
