#include "brash/fem/shell_model.h"

#include <stdexcept>

namespace brash::fem {

ShellModel::ShellModel(TriangleMesh mesh, double thickness, const ShellMaterial& material)
    : mesh_(std::move(mesh)),
      thickness_(mesh_.triangles.size(), thickness),
      material_(mesh_.triangles.size(), material),
      fixed_(6 * mesh_.nodes.size(), 0) {}

void ShellModel::set_section(const std::vector<int>& triangles, double thickness,
                             const ShellMaterial& material) {
  for (int t : triangles) {
    thickness_.at(t) = thickness;
    material_.at(t) = material;
  }
}

void ShellModel::fix(int node, int dof) { fixed_.at(6 * node + dof) = 1; }

void ShellModel::add_spring(int node, const std::array<double, 6>& k) { springs_.emplace_back(node, k); }

void ShellModel::add_point_mass(int node, double mass) { point_masses_.emplace_back(node, mass); }

void ShellModel::add_horizontal_mass(int node, double mass) { horizontal_masses_.emplace_back(node, mass); }

void ShellModel::assemble(MassKind kind) {
  const int n = n_dof();
  free_of_.assign(n, -1);
  n_free_ = 0;
  for (int d = 0; d < n; ++d)
    if (!fixed_[d]) free_of_[d] = n_free_++;
  std::vector<Eigen::Triplet<double>> kt, mt, kh, mh;
  kt.reserve(mesh_.triangles.size() * 18 * 18);
  mt.reserve(mesh_.triangles.size() * 18 * 18);
  node_mass_ = Eigen::VectorXd::Zero(Eigen::Index(mesh_.nodes.size()));
  for (std::size_t e = 0; e < mesh_.triangles.size(); ++e) {
    const auto& tri = mesh_.triangles[e];
    const std::array<Vec3, 3> c{mesh_.nodes[tri[0]], mesh_.nodes[tri[1]], mesh_.nodes[tri[2]]};
    const ShellMatrices em = shell_triangle(c, thickness_[e], material_[e], kind);
    const double area = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
    for (int a = 0; a < 3; ++a) node_mass_(tri[a]) += material_[e].density * thickness_[e] * area / 3.0;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 6; ++i) {
        const int r = free_of_[6 * tri[a] + i];
        for (int b = 0; b < 3; ++b)
          for (int j = 0; j < 6; ++j) {
            const int s = free_of_[6 * tri[b] + j];
            if (s < 0) continue;
            const double k = em.stiffness(6 * a + i, 6 * b + j), m = em.mass(6 * a + i, 6 * b + j);
            if (r < 0) {  // a held DOF: its row gives the support reaction
              if (k != 0.0) kh.emplace_back(6 * tri[a] + i, s, k);
              if (m != 0.0) mh.emplace_back(6 * tri[a] + i, s, m);
              continue;
            }
            if (k != 0.0) kt.emplace_back(r, s, k);
            if (m != 0.0) mt.emplace_back(r, s, m);
          }
      }
  }
  for (const auto& [node, k] : springs_)
    for (int d = 0; d < 6; ++d) {
      const int r = free_of_[6 * node + d];
      if (r >= 0 && k[d] != 0.0) kt.emplace_back(r, r, k[d]);
    }
  for (const auto& [node, m] : point_masses_) {
    node_mass_(node) += m;
    for (int d = 0; d < 3; ++d) {
      const int r = free_of_[6 * node + d];
      if (r >= 0) mt.emplace_back(r, r, m);
    }
  }
  for (const auto& [node, m] : horizontal_masses_)
    for (int d = 0; d < 2; ++d) {
      const int r = free_of_[6 * node + d];
      if (r >= 0) mt.emplace_back(r, r, m);
    }
  K_.resize(n_free_, n_free_);
  M_.resize(n_free_, n_free_);
  K_.setFromTriplets(kt.begin(), kt.end());
  M_.setFromTriplets(mt.begin(), mt.end());
  K_held_.resize(n, n_free_);
  M_held_.resize(n, n_free_);
  K_held_.setFromTriplets(kh.begin(), kh.end());
  M_held_.setFromTriplets(mh.begin(), mh.end());
}

Eigen::VectorXd ShellModel::support_reactions(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                              const Eigen::VectorXd& a, const Eigen::VectorXd& f, double c_m,
                                              double c_k) const {
  const Eigen::VectorXd uf = restrict_to_free(u), vf = restrict_to_free(v), af = restrict_to_free(a);
  Eigen::VectorXd r = K_held_ * (uf + c_k * vf) + M_held_ * (af + c_m * vf);
  for (int d = 0; d < n_dof(); ++d) {
    if (fixed_[d])
      r(d) -= f(d);
    else
      r(d) = 0.0;
  }
  for (const auto& [node, k] : springs_)
    for (int d = 0; d < 6; ++d)
      if (!fixed_[6 * node + d]) r(6 * node + d) -= k[d] * u(6 * node + d);
  return r;
}

Eigen::VectorXd ShellModel::restrict_to_free(const Eigen::VectorXd& full) const {
  Eigen::VectorXd out;
  restrict_to_free(full, out);
  return out;
}

void ShellModel::restrict_to_free(const Eigen::VectorXd& full, Eigen::VectorXd& free) const {
  free.resize(n_free_);  // every entry is written: free_of_ numbers the free DOF 0 … n_free − 1
  for (int d = 0; d < n_dof(); ++d)
    if (free_of_[d] >= 0) free(free_of_[d]) = full(d);
}

Eigen::VectorXd ShellModel::expand_to_full(const Eigen::VectorXd& free) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n_dof());
  for (int d = 0; d < n_dof(); ++d)
    if (free_of_[d] >= 0) out(d) = free(free_of_[d]);
  return out;
}

}  // namespace brash::fem
