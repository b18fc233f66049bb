#pragma once
// Assembly of the shell: element matrices scattered into global sparse K and M (6 DOF per node:
// u_x, u_y, u_z, θ_x, θ_y, θ_z), per-triangle thickness and material, constrained DOFs, nodal springs
// and point masses, and the reduction to the free DOFs (docs/design/PHYSICS.md §2).
#include <Eigen/Sparse>
#include <vector>

#include "brash/fem/mesh.h"
#include "brash/fem/shell_element.h"

namespace brash::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;

class ShellModel {
 public:
  // Every triangle gets `thickness` and `material` until set_section changes some.
  ShellModel(TriangleMesh mesh, double thickness, const ShellMaterial& material);

  void set_section(const std::vector<int>& triangles, double thickness, const ShellMaterial& material);
  // Holds DOF `dof` (0…5) of a node.
  void fix(int node, int dof);
  void fix_all(int node) {
    for (int d = 0; d < 6; ++d) fix(node, d);
  }
  void add_spring(int node, const std::array<double, 6>& stiffness);
  void add_point_mass(int node, double mass);
  // Mass on the horizontal translations only (x, y): hydrodynamic added mass.
  void add_horizontal_mass(int node, double mass);

  // Assembles K and M over all DOF, then the free-DOF blocks.
  void assemble(MassKind mass);

  const TriangleMesh& mesh() const { return mesh_; }
  int n_dof() const { return 6 * int(mesh_.nodes.size()); }
  int n_free() const { return n_free_; }
  // Free index of a global DOF (6·node + dof), or −1 where it is fixed.
  int free_index(int node, int dof) const { return free_of_[6 * node + dof]; }
  const SparseMatrix& stiffness() const { return K_; }                     // free × free
  const SparseMatrix& mass() const { return M_; }                          // free × free
  const Eigen::VectorXd& lumped_nodal_mass() const { return node_mass_; }  // per node, kg
  double thickness(int triangle) const { return thickness_[triangle]; }
  const ShellMaterial& material(int triangle) const { return material_[triangle]; }

  // Forces and moments the supports exert on the structure (6 per node, all nodes): at held DOF
  // R = (K u + M a + C v − f)_held with C = c_m·M + c_k·K, and at springs −k·u. Arguments are full
  // vectors (n_dof).
  Eigen::VectorXd support_reactions(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                    const Eigen::VectorXd& a, const Eigen::VectorXd& f, double c_m,
                                    double c_k) const;

  // Global vector (n_dof) ↔ free vector (n_free).
  Eigen::VectorXd restrict_to_free(const Eigen::VectorXd& full) const;
  void restrict_to_free(const Eigen::VectorXd& full, Eigen::VectorXd& free) const;  // into `free` (resized)
  Eigen::VectorXd expand_to_full(const Eigen::VectorXd& free) const;

 private:
  TriangleMesh mesh_;
  std::vector<double> thickness_;
  std::vector<ShellMaterial> material_;
  std::vector<char> fixed_;
  std::vector<std::pair<int, std::array<double, 6>>> springs_;
  std::vector<std::pair<int, double>> point_masses_, horizontal_masses_;
  std::vector<int> free_of_;
  int n_free_ = 0;
  SparseMatrix K_, M_;
  SparseMatrix K_held_, M_held_;  // rows: all DOF (only held ones filled); columns: free DOF
  Eigen::VectorXd node_mass_;
};

}  // namespace brash::fem
