#pragma once
// Independent references for the completeness tests: the dense backend's full spectrum and
// Sylvester counts from Eigen's dense LDLᵀ, neither of which shares code with the sparse
// backends or the completeness check under test.
#include <Eigen/Dense>

#include "backend_dense/dense_backend.hpp"
#include "chladni/dense_solve.hpp"

namespace chladni::test {

/// Every eigenvalue of the pencil, from the dense backend.
inline Eigen::VectorXd dense_spectrum(const GeneralizedProblem& p) {
  SolverRequest r;
  r.modes = static_cast<int>(p.unknowns());
  return solve_dense(p, r).eigenvalues;
}

/// Eigenvalues of (K, M) below σ, from Eigen's dense LDLᵀ.
inline long long dense_count(const GeneralizedProblem& p, double sigma) {
  const Eigen::MatrixXd A = Eigen::MatrixXd(p.K) - sigma * Eigen::MatrixXd(p.M);
  return (Eigen::LDLT<Eigen::MatrixXd>(A).vectorD().array() < 0).count();
}

}  // namespace chladni::test
