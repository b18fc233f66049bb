#include "brash/coupling/structure_surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace brash::coupling {

StructureSurface::StructureSurface(const fem::TriangleMesh& mesh, std::vector<double> half_thickness,
                                   bool two_sided, Outward outward)
    : tris_(mesh.triangles),
      x0_(mesh.nodes),
      half_t_(std::move(half_thickness)),
      two_sided_(two_sided),
      outward_(outward),
      node_faces_(mesh.nodes.size()) {
  for (double h : half_t_) max_half_t_ = std::max(max_half_t_, h);
  for (int t = 0; t < int(tris_.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = tris_[t][k], b = tris_[t][(k + 1) % 3];
      edges_[{std::min(a, b), std::max(a, b)}].push_back(t);
      node_faces_[a].push_back(t);
    }
  }
  update(Eigen::VectorXd::Zero(6 * Eigen::Index(x0_.size())),
         Eigen::VectorXd::Zero(6 * Eigen::Index(x0_.size())));
}

const std::vector<int>& StructureSurface::edge_faces(int a, int b) const {
  return edges_.at({std::min(a, b), std::max(a, b)});
}

void StructureSurface::update(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double horizon) {
  u_ = u;
  v_ = v;
  horizon_ = std::max(0.0, horizon);
  // The grid must hold over the whole interval: the motion is linear in s, so a node's largest
  // distance from its grid position is at one end. Check the far end first, then the near one
  // (which rebuilds at s = 0 if needed, after which the far end is checked again by advance_to).
  s_ = horizon_;
  check_grid();
  s_ = 0.0;
  check_grid();
}

void StructureSurface::advance_to(double s) {
  s_ = s;
  if (s > horizon_ || s < 0.0) check_grid();  // outside the interval update() checked
}

void StructureSurface::check_grid() {
  double moved2 = x_grid_.empty() ? 1e300 : 0.0;
  for (std::size_t n = 0; n < x_grid_.size(); ++n)
    moved2 = std::max(moved2, (node(int(n)) - x_grid_[n]).squaredNorm());
  if (moved2 > margin_ * margin_) {
    rebuild_grid();
    // After a rebuild at the current s, the rest of the interval is checked step by step.
    horizon_ = s_;
  }
}

Vec3 StructureSurface::outward_normal(int t) const {
  const auto& tri = tris_[std::size_t(t)];
  const Vec3 a = node(tri[0]), b = node(tri[1]), c = node(tri[2]);
  Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 m = (a + b + c) / 3.0;
  const Vec3 radial(m.x(), m.y(), 0.0);
  if (outward_ == Outward::radial && n.dot(radial) < 0.0) n = -n;  // outward: away from the z axis
  return n;
}

void StructureSurface::rebuild_grid() {
  ++grid_generation_;
  x_grid_.resize(x0_.size());
  for (std::size_t n = 0; n < x0_.size(); ++n) x_grid_[n] = node(int(n));
  const std::vector<Vec3>& pos = x_grid_;  // the node positions now
  lo_ = pos[0];
  hi_ = pos[0];
  for (const Vec3& p : pos) {
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  // Cells one mean triangle edge wide (measured best for the sphere-centre listing below); spheres
  // inflated by a margin of a tenth of an edge.
  double edge = 0.0;
  for (const auto& t : tris_) edge += (pos[t[1]] - pos[t[0]]).norm();
  edge /= double(tris_.size());
  margin_ = 0.1 * edge;
  lo_ -= Vec3::Constant(max_half_t_ + margin_);
  hi_ += Vec3::Constant(max_half_t_ + margin_);
  cell_ = std::max(edge, 1e-9);
  const Vec3 span = hi_ - lo_;
  nx_ = std::max(1, int(std::ceil(span.x() / cell_)));
  ny_ = std::max(1, int(std::ceil(span.y() / cell_)));
  nz_ = std::max(1, int(std::ceil(span.z() / cell_)));
  const std::size_t nc = std::size_t(nx_) * ny_ * nz_;
  // Bounding spheres about the centroids; each triangle is listed once, in the cell of its centre
  // (a query walks the cells within its reach plus the largest sphere radius).
  sphere_centre_.resize(tris_.size());
  sphere_radius_.resize(tris_.size());
  max_sphere_radius_ = 0.0;
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    const Vec3 c = (pos[tris_[t][0]] + pos[tris_[t][1]] + pos[tris_[t][2]]) / 3.0;
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) r2 = std::max(r2, (pos[tris_[t][k]] - c).squaredNorm());
    sphere_centre_[t] = c;
    sphere_radius_[t] = std::sqrt(r2) + half_t_[t] + margin_;
    max_sphere_radius_ = std::max(max_sphere_radius_, sphere_radius_[t]);
  }
  std::vector<std::vector<int>> cells(nc);
  auto clampi = [](int v, int hi) { return std::min(std::max(v, 0), hi - 1); };
  for (int t = 0; t < int(tris_.size()); ++t) {
    const Vec3& c = sphere_centre_[std::size_t(t)];
    const int i = clampi(int(std::floor((c.x() - lo_.x()) / cell_)), nx_);
    const int j = clampi(int(std::floor((c.y() - lo_.y()) / cell_)), ny_);
    const int k = clampi(int(std::floor((c.z() - lo_.z()) / cell_)), nz_);
    cells[std::size_t(i) + std::size_t(nx_) * (std::size_t(j) + std::size_t(ny_) * k)].push_back(t);
  }
  cell_start_.assign(nc + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) cell_start_[c + 1] = cell_start_[c] + int(cells[c].size());
  cell_tris_.clear();
  cell_tris_.reserve(std::size_t(cell_start_[nc]));
  for (const auto& c : cells) cell_tris_.insert(cell_tris_.end(), c.begin(), c.end());
}

void StructureSurface::candidates_near(const Vec3& x, double reach, std::vector<int>& out) const {
  out.clear();
  const double w = reach + max_sphere_radius_;  // centres farther than this cannot qualify
  const Vec3 lo = x - Vec3::Constant(w), hi = x + Vec3::Constant(w);
  if ((lo.array() > hi_.array()).any() || (hi.array() < lo_.array()).any()) return;
  auto clampi = [](int v, int n) { return std::min(std::max(v, 0), n - 1); };
  const int i0 = clampi(int(std::floor((lo.x() - lo_.x()) / cell_)), nx_),
            i1 = clampi(int(std::floor((hi.x() - lo_.x()) / cell_)), nx_);
  const int j0 = clampi(int(std::floor((lo.y() - lo_.y()) / cell_)), ny_),
            j1 = clampi(int(std::floor((hi.y() - lo_.y()) / cell_)), ny_);
  const int k0 = clampi(int(std::floor((lo.z() - lo_.z()) / cell_)), nz_),
            k1 = clampi(int(std::floor((hi.z() - lo_.z()) / cell_)), nz_);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j) {
      const std::size_t row = std::size_t(nx_) * (std::size_t(j) + std::size_t(ny_) * k);
      for (int e = cell_start_[row + i0]; e < cell_start_[row + i1 + 1];
           ++e) {  // cells i0..i1 are contiguous
        const int t = cell_tris_[std::size_t(e)];
        if (within_reach(x, reach, t)) out.push_back(t);
      }
    }
  std::sort(out.begin(), out.end());  // each triangle is listed once; in index order for the caller
}

void StructureSurface::candidates_among(const Vec3& x, double reach, const std::vector<int>& listed,
                                        std::vector<int>& out) const {
  out.clear();
  for (const int t : listed)  // the same test as candidates_near, so the same triangles
    if (within_reach(x, reach, t)) out.push_back(t);
}

}  // namespace brash::coupling
