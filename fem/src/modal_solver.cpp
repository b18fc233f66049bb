#include "brash/fem/modal_solver.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <Eigen/CholmodSupport>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace brash::fem {
namespace {

// y = (K − σM)⁻¹ x with one CHOLMOD factorization (the operation Spectra's shift-invert mode needs).
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M)
      : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    const Eigen::SparseMatrix<double> A = K_ - sigma * M_;
    chol_.compute(A);
    if (chol_.info() != Eigen::Success) {
      throw std::runtime_error(
          "modal solver: K − σM is not positive definite; lower the shift (a free "
          "structure needs a negative shift)");
    }
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const Eigen::VectorXd> xv(x, rows());
    Eigen::Map<Eigen::VectorXd> yv(y, rows());
    yv = chol_.solve(xv);
  }

 private:
  const Eigen::SparseMatrix<double>& K_;
  const Eigen::SparseMatrix<double>& M_;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> chol_;
};

}  // namespace

Eigen::VectorXd Modes::frequency() const { return omega2.cwiseMax(0.0).cwiseSqrt() / (2.0 * M_PI); }

Modes lowest_modes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M, int n_modes,
                   double shift) {
  const int n = int(K.rows());
  if (n_modes < 1 || n_modes >= n) throw std::invalid_argument("modal solver: need 1 ≤ modes < DOF count");
  CholmodShiftInvert op(K, M);
  Spectra::SparseSymMatProd<double> bop(M);
  const int ncv = std::min(n, std::max(2 * n_modes + 1, 20));
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigs(op, bop, n_modes, ncv, shift);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("modal solver: Lanczos did not converge");
  const Eigen::VectorXd val = eigs.eigenvalues();
  const Eigen::MatrixXd vec = eigs.eigenvectors();
  std::vector<int> order(val.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return val(a) < val(b); });
  Modes out;
  out.omega2.resize(n_modes);
  out.shapes.resize(n, n_modes);
  for (int k = 0; k < n_modes; ++k) {
    out.omega2(k) = val(order[k]);
    Eigen::VectorXd phi = vec.col(order[k]);
    phi /= std::sqrt(phi.dot(M * phi));
    out.shapes.col(k) = phi;
  }
  return out;
}

}  // namespace brash::fem
