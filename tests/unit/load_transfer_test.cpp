// Static equivalence of the load transfer (docs/design/PHYSICS.md §3): for random contacts on random triangles,
// Σ nodal forces = −F and Σ (x_a × f_a + m_a) = p × (−F) − T, to 1e-12 relative. And the closest
// point's barycentric coordinates reproduce it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "brash/coupling/load_transfer.h"
#include "brash/coupling/sphere_triangle.h"

using namespace brash::coupling;

TEST(LoadTransfer, NodalLoadsAreStaticallyEquivalent) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&]() { return Vec3(u(rng), u(rng), u(rng)); };
  int regions[3] = {0, 0, 0};
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 a = rv() * 3, b = rv() * 3, c = rv() * 3;
    const Vec3 x = rv() * 4;  // particle centre
    const ClosestPoint cp = closest_point_on_triangle(x, a, b, c);
    ++regions[int(cp.feature)];
    const Vec3 q = cp.bary[0] * a + cp.bary[1] * b + cp.bary[2] * c;
    ASSERT_LT((q - cp.point).norm(), 1e-12 * 10);
    const Vec3 nc = (x - q).normalized();
    const double half_t = 0.05, delta = 0.01;
    const Vec3 p = q + (half_t - 0.5 * delta) * nc;
    const Vec3 F = rv() * 1e3, T = rv() * 10;
    const NodalLoads L = equivalent_nodal_loads(cp.bary, p - q, F, T);
    Vec3 fs = Vec3::Zero(), ms = Vec3::Zero();
    const Vec3 xs[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      fs += L.force[k];
      ms += xs[k].cross(L.force[k]) + L.moment[k];
    }
    const Vec3 m_ref = p.cross(-F) - T;
    const double scale = F.norm() * (p.norm() + 1.0) + T.norm();
    EXPECT_LT((fs + F).norm(), 1e-12 * F.norm());
    EXPECT_LT((ms - m_ref).norm(), 1e-12 * scale);
  }
  // All three regions were exercised.
  EXPECT_GT(regions[0], 50);
  EXPECT_GT(regions[1], 50);
  EXPECT_GT(regions[2], 50);
}

// The closest point is the true minimum of the distance over the triangle (sampled).
TEST(LoadTransfer, ClosestPointIsTheMinimum) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0), s(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng)),
        x(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const double d = (x - closest_point_on_triangle(x, a, b, c).point).norm();
    for (int k = 0; k < 300; ++k) {
      double l1 = s(rng), l2 = s(rng);
      if (l1 + l2 > 1) {
        l1 = 1 - l1;
        l2 = 1 - l2;
      }
      const Vec3 y = a + l1 * (b - a) + l2 * (c - a);
      EXPECT_GE((x - y).norm(), d - 1e-12);
    }
  }
}
