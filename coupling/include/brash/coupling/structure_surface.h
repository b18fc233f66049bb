#pragma once
// The structure's contact surface (docs/design/PHYSICS.md §3): the two skins at t/2 from the mid-surface
// triangles, rounded at edges and vertices, moving with the structure. Holds the current node
// positions and velocities, outward normals, the mesh's edge and vertex adjacency, and a uniform
// grid over the triangles (rebuilt when the structure has moved more than a margin) for the broad
// phase.
//
// "Outer" is the side facing away from the structure's axis (the z axis through the origin for the
// cylindrical structures brash models); `two_sided` allows contact on both skins.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "brash/fem/mesh.h"

namespace brash::coupling {

using Vec3 = Eigen::Vector3d;

class StructureSurface {
 public:
  // outward: radial = away from the z axis (cylindrical structures); winding = each triangle's
  // right-hand normal (plates and other open meshes whose winding says which side is out).
  enum class Outward { radial, winding };
  StructureSurface(const fem::TriangleMesh& mesh, std::vector<double> half_thickness, bool two_sided,
                   Outward outward = Outward::radial);

  // Node displacements and velocities, 6 per node (translations, rotations) as the FEM orders them,
  // and the longest time `horizon` the surface will be moved on by advance_to before the next update
  // (the grid is checked over the whole interval once, here). The surface is then at s = 0.
  void update(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity, double horizon = 0.0);
  // Moves the surface to s = `s` since the last update (node n at x0 + (u + s·v)).
  void advance_to(double s);

  int n_triangles() const { return int(tris_.size()); }
  const std::array<int, 3>& triangle(int t) const { return tris_[t]; }
  Vec3 node(int n) const {
    return x0_[std::size_t(n)] +
           (u_.segment<3>(6 * Eigen::Index(n)) + s_ * v_.segment<3>(6 * Eigen::Index(n)));
  }
  Vec3 node_velocity(int n) const { return v_.segment<3>(6 * Eigen::Index(n)); }
  Vec3 node_rotation_rate(int n) const { return v_.segment<3>(6 * Eigen::Index(n) + 3); }
  Vec3 outward_normal(int t) const;
  double half_thickness(int t) const { return half_t_[t]; }
  double max_half_thickness() const { return max_half_t_; }
  bool two_sided() const { return two_sided_; }
  // Triangles sharing the edge (a, b) (one or two), and the triangles around node n.
  const std::vector<int>& edge_faces(int a, int b) const;
  const std::vector<int>& node_faces(int n) const { return node_faces_[n]; }
  // Triangles whose skin may come within `reach` of x (ascending, once each): those of the grid
  // cells x ± (reach + the largest half thickness) overlaps whose bounding sphere (taken at the
  // grid's build, grown by the skin and the margin) is within `reach` of x.
  void candidates_near(const Vec3& x, double reach, std::vector<int>& out) const;
  // The triangles of `listed` (ascending) that candidates_near(x, reach) would return. `listed` must
  // hold all of them: candidates_near(x_l, reach + s) at some x_l with |x − x_l| ≤ s, taken while
  // the grid was the current one (same grid_generation()).
  void candidates_among(const Vec3& x, double reach, const std::vector<int>& listed,
                        std::vector<int>& out) const;
  // Counts the grid's rebuilds: lists from candidates_near hold only while it is unchanged.
  std::int64_t grid_generation() const { return grid_generation_; }
  const Vec3& box_lo() const { return lo_; }
  const Vec3& box_hi() const { return hi_; }

 private:
  // The one broad-phase test: triangle t's bounding sphere within `reach` of x.
  bool within_reach(const Vec3& x, double reach, int t) const {
    const double r = reach + sphere_radius_[std::size_t(t)];
    return (x - sphere_centre_[std::size_t(t)]).squaredNorm() <= r * r;
  }
  void rebuild_grid();
  // Rebuilds the grid if some node at the current s is farther than the margin from where it was.
  void check_grid();
  // Node positions at the last grid build; the grid's boxes are inflated by margin_, so it stays a
  // superset of the candidates until some node has moved more than margin_ (then it is rebuilt).
  std::vector<Vec3> x_grid_;
  double margin_ = 0.0;
  std::vector<std::array<int, 3>> tris_;
  std::vector<Vec3> x0_;
  Eigen::VectorXd u_, v_;  // the structure's displacement and velocity at the last update
  double s_ = 0.0;         // time since the last update
  double horizon_ = 0.0;   // the grid holds for s in [0, horizon_] (checked at update)
  std::vector<double> half_t_;
  double max_half_t_ = 0.0;
  bool two_sided_ = false;
  Outward outward_ = Outward::radial;
  std::map<std::pair<int, int>, std::vector<int>> edges_;
  std::vector<std::vector<int>> node_faces_;
  // Grid.
  Vec3 lo_, hi_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<int> cell_start_, cell_tris_;
  std::vector<Vec3> sphere_centre_;    // per triangle, at the grid's build
  std::vector<double> sphere_radius_;  // circumradius about the centroid + half thickness + margin
  double max_sphere_radius_ = 0.0;
  std::int64_t grid_generation_ = 0;
};

}  // namespace brash::coupling
