#pragma once
// K φ = ω² M φ: the lowest modes by shift-invert Lanczos (Spectra's SymGEigsShiftSolver) on a
// CHOLMOD factorization of K − σM; mass-normalized (φᵀ M φ = 1). A free structure needs σ < 0.
#include <Eigen/Sparse>
#include <vector>

namespace brash::fem {

struct Modes {
  Eigen::VectorXd omega2;             // ω², ascending
  Eigen::MatrixXd shapes;             // free DOF × modes, mass-normalized
  Eigen::VectorXd frequency() const;  // Hz
};

// Lowest `n_modes` modes; `shift` σ (rad²/s²), below the lowest eigenvalue.
Modes lowest_modes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M, int n_modes,
                   double shift = 0.0);

}  // namespace brash::fem
