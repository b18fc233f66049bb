#pragma once
// K u = f by sparse Cholesky (CHOLMOD through Eigen), factorized once (Eigen solver idiom:
// analyze_pattern, factorize, solve, with a checked status).
#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <stdexcept>

namespace brash::fem {

class StaticSolver {
 public:
  explicit StaticSolver(const Eigen::SparseMatrix<double>& K) {
    chol_.analyzePattern(K);
    chol_.factorize(K);
    if (chol_.info() != Eigen::Success) {
      throw std::runtime_error(
          "static solver: the stiffness matrix is not positive definite "
          "(is the structure held against rigid-body motion?)");
    }
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& f) const {
    Eigen::VectorXd u = chol_.solve(f);
    if (chol_.info() != Eigen::Success) throw std::runtime_error("static solver: solve failed");
    return u;
  }

 private:
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> chol_;
};

}  // namespace brash::fem
