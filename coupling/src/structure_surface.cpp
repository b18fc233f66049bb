#include "brash/coupling/structure_surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace brash::coupling {

StructureSurface::StructureSurface(const fem::TriangleMesh& mesh, std::vector<double> half_thickness, bool two_sided,
                                   Outward outward)
    : tris_(mesh.triangles), x0_(mesh.nodes), x_(mesh.nodes), v_(mesh.nodes.size(), Vec3::Zero()),
      w_(mesh.nodes.size(), Vec3::Zero()), half_t_(std::move(half_thickness)), two_sided_(two_sided),
      outward_(outward), node_faces_(mesh.nodes.size()) {
  for (double h : half_t_) max_half_t_ = std::max(max_half_t_, h);
  for (int t = 0; t < int(tris_.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = tris_[t][k], b = tris_[t][(k + 1) % 3];
      edges_[{std::min(a, b), std::max(a, b)}].push_back(t);
      node_faces_[a].push_back(t);
    }
  }
  normal_.resize(tris_.size());
  update(Eigen::VectorXd::Zero(6 * Eigen::Index(x0_.size())), Eigen::VectorXd::Zero(6 * Eigen::Index(x0_.size())));
}

const std::vector<int>& StructureSurface::edge_faces(int a, int b) const {
  return edges_.at({std::min(a, b), std::max(a, b)});
}

void StructureSurface::update(const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  for (std::size_t n = 0; n < x0_.size(); ++n) {
    x_[n] = x0_[n] + u.segment<3>(Eigen::Index(6 * n));
    v_[n] = v.segment<3>(Eigen::Index(6 * n));
    w_[n] = v.segment<3>(Eigen::Index(6 * n + 3));
  }
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    const Vec3& a = x_[tris_[t][0]];
    Vec3 n = (x_[tris_[t][1]] - a).cross(x_[tris_[t][2]] - a).normalized();
    const Vec3 c = (a + x_[tris_[t][1]] + x_[tris_[t][2]]) / 3.0;
    const Vec3 radial(c.x(), c.y(), 0.0);
    if (outward_ == Outward::radial && n.dot(radial) < 0.0) n = -n;  // outward: away from the z axis
    normal_[t] = n;
  }
  double moved2 = x_grid_.empty() ? 1e300 : 0.0;
  for (std::size_t n = 0; n < x_grid_.size(); ++n) moved2 = std::max(moved2, (x_[n] - x_grid_[n]).squaredNorm());
  if (moved2 > margin_ * margin_) rebuild_grid();
}

void StructureSurface::rebuild_grid() {
  x_grid_ = x_;
  lo_ = x_[0];
  hi_ = x_[0];
  for (const Vec3& p : x_) {
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  // Cells about two mean triangle edges wide; boxes inflated by a margin of a tenth of an edge.
  double edge = 0.0;
  for (const auto& t : tris_) edge += (x_[t[1]] - x_[t[0]]).norm();
  edge /= double(tris_.size());
  margin_ = 0.1 * edge;
  lo_ -= Vec3::Constant(max_half_t_ + margin_);
  hi_ += Vec3::Constant(max_half_t_ + margin_);
  cell_ = std::max(2.0 * edge, 1e-9);
  const Vec3 span = hi_ - lo_;
  nx_ = std::max(1, int(std::ceil(span.x() / cell_)));
  ny_ = std::max(1, int(std::ceil(span.y() / cell_)));
  nz_ = std::max(1, int(std::ceil(span.z() / cell_)));
  const std::size_t nc = std::size_t(nx_) * ny_ * nz_;
  std::vector<std::vector<int>> cells(nc);
  auto clampi = [](int v, int hi) { return std::min(std::max(v, 0), hi - 1); };
  for (int t = 0; t < int(tris_.size()); ++t) {
    Vec3 a = x_[tris_[t][0]], b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(x_[tris_[t][k]]);
      b = b.cwiseMax(x_[tris_[t][k]]);
    }
    a -= Vec3::Constant(half_t_[t] + margin_);
    b += Vec3::Constant(half_t_[t] + margin_);
    const int i0 = clampi(int(std::floor((a.x() - lo_.x()) / cell_)), nx_), i1 = clampi(int(std::floor((b.x() - lo_.x()) / cell_)), nx_);
    const int j0 = clampi(int(std::floor((a.y() - lo_.y()) / cell_)), ny_), j1 = clampi(int(std::floor((b.y() - lo_.y()) / cell_)), ny_);
    const int k0 = clampi(int(std::floor((a.z() - lo_.z()) / cell_)), nz_), k1 = clampi(int(std::floor((b.z() - lo_.z()) / cell_)), nz_);
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) cells[std::size_t(i) + std::size_t(nx_) * (std::size_t(j) + std::size_t(ny_) * k)].push_back(t);
  }
  cell_start_.assign(nc + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) cell_start_[c + 1] = cell_start_[c] + int(cells[c].size());
  cell_tris_.clear();
  cell_tris_.reserve(std::size_t(cell_start_[nc]));
  for (const auto& c : cells) cell_tris_.insert(cell_tris_.end(), c.begin(), c.end());
}

void StructureSurface::candidates(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const {
  out.clear();
  if ((lo.array() > hi_.array()).any() || (hi.array() < lo_.array()).any()) return;
  auto clampi = [](int v, int n) { return std::min(std::max(v, 0), n - 1); };
  const int i0 = clampi(int(std::floor((lo.x() - lo_.x()) / cell_)), nx_), i1 = clampi(int(std::floor((hi.x() - lo_.x()) / cell_)), nx_);
  const int j0 = clampi(int(std::floor((lo.y() - lo_.y()) / cell_)), ny_), j1 = clampi(int(std::floor((hi.y() - lo_.y()) / cell_)), ny_);
  const int k0 = clampi(int(std::floor((lo.z() - lo_.z()) / cell_)), nz_), k1 = clampi(int(std::floor((hi.z() - lo_.z()) / cell_)), nz_);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = std::size_t(i) + std::size_t(nx_) * (std::size_t(j) + std::size_t(ny_) * k);
        out.insert(out.end(), cell_tris_.begin() + cell_start_[c], cell_tris_.begin() + cell_start_[c + 1]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace brash::coupling
