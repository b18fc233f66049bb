// Closest point on a triangle by Voronoi regions (Ericson 2005, §5.1.5).
#include "brash/coupling/sphere_triangle.h"

namespace brash::coupling {

ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  ClosestPoint r;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    r.point = a;
    r.bary = {1, 0, 0};
    r.feature = Feature::vertex;
    r.index = 0;
    return r;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    r.point = b;
    r.bary = {0, 1, 0};
    r.feature = Feature::vertex;
    r.index = 1;
    return r;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    r.point = a + v * ab;
    r.bary = {1 - v, v, 0};
    r.feature = Feature::edge;
    r.index = 0;  // edge a–b
    return r;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    r.point = c;
    r.bary = {0, 0, 1};
    r.feature = Feature::vertex;
    r.index = 2;
    return r;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    r.point = a + w * ac;
    r.bary = {1 - w, 0, w};
    r.feature = Feature::edge;
    r.index = 2;  // edge c–a
    return r;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    r.point = b + w * (c - b);
    r.bary = {0, 1 - w, w};
    r.feature = Feature::edge;
    r.index = 1;  // edge b–c
    return r;
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  r.point = a + ab * v + ac * w;
  r.bary = {1 - v - w, v, w};
  r.feature = Feature::face;
  return r;
}

}  // namespace brash::coupling
