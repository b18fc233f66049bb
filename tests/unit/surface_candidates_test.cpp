// The structure surface's broad phase: a particle's list taken with reach R + s holds, anywhere
// within s of where it was taken, exactly the candidates a fresh query would return (the contact
// phase reuses such lists between steps), and every triangle within reach is a candidate.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "brash/coupling/sphere_triangle.h"
#include "brash/coupling/structure_surface.h"
#include "brash/fem/mesh.h"

using namespace brash;
using coupling::Vec3;

TEST(SurfaceCandidates, ListWithinItsSkinEqualsAFreshQuery) {
  const fem::TriangleMesh mesh =
      fem::make_cylinder_mesh(fem::CylinderMeshSpec{0.55, 0.01, 2.0, -1.0, 1400, 0.0, 0.0});
  const coupling::StructureSurface surf(mesh, std::vector<double>(mesh.triangles.size(), 0.005), false);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), u(-1.0, 1.0);
  const double R = 0.05, s = 0.25 * R;
  int compared = 0, nonempty = 0;
  std::vector<int> listed, fresh, among;
  for (int k = 0; k < 400; ++k) {
    const double phi = angle(rng), rho = 0.275 + R * (1.5 * u(rng) + 0.5);
    const Vec3 x_l(rho * std::cos(phi), rho * std::sin(phi), 0.9 * u(rng));
    surf.candidates_near(x_l, R + s, listed);
    for (int m = 0; m < 5; ++m) {
      const Vec3 x = x_l + s * Vec3(u(rng), u(rng), u(rng)).normalized() * std::abs(u(rng));
      surf.candidates_near(x, R, fresh);
      surf.candidates_among(x, R, listed, among);
      EXPECT_EQ(among, fresh) << "query " << k << "." << m;
      ++compared;
      nonempty += fresh.empty() ? 0 : 1;
      // No triangle within R + its half thickness of x is missing (the narrow phase's test).
      for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        const auto& tri = mesh.triangles[t];
        const coupling::ClosestPoint cp = coupling::closest_point_on_triangle(
            x, mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]);
        if ((x - cp.point).norm() < R + surf.half_thickness(t)) {
          EXPECT_TRUE(std::binary_search(fresh.begin(), fresh.end(), t)) << "triangle " << t;
        }
      }
    }
  }
  EXPECT_EQ(compared, 2000);
  EXPECT_GT(nonempty, 500);
}
