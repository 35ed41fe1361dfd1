#pragma once
// Checks shared by the backend tests: the worst residual of a solver result, the worst
// relative eigenvalue error against a reference, the angle between two eigenspaces, and the
// pencil (K, I).
#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <catch2/catch.hpp>
#include <utility>

#include "chladni/modal_analysis.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni::test {

/// max over modes of ‖Kx − λMx‖ / (‖K‖₁ ‖x‖).
inline double worst_residual(const GeneralizedProblem& p, const SolverResult& r) {
  const double norm_k = one_norm(p.K);
  double worst = 0;
  for (Eigen::Index k = 0; k < r.vectors.cols(); ++k) {
    const Eigen::VectorXd x = r.vectors.col(k);
    const Eigen::VectorXd res = p.K * x - r.eigenvalues[k] * (p.M * x);
    worst = std::max(worst, res.norm() / (norm_k * x.norm()));
  }
  return worst;
}

inline double worst_relative_error(const Eigen::VectorXd& got, const Eigen::VectorXd& expected) {
  REQUIRE(got.size() == expected.size());
  return ((got - expected).array().abs() / expected.array().abs()).maxCoeff();
}

/// Smallest cosine of the principal angles between the spans of two M-orthonormal bases.
inline double min_principal_cosine(const Eigen::MatrixXd& Q1, const Eigen::MatrixXd& Q2,
                                   const SparseMatrix& M) {
  const Eigen::MatrixXd C = Q1.transpose() * (M * Q2);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(C).singularValues().minCoeff();
}

/// The pencil (K, I): every mass 1.
inline GeneralizedProblem unit_mass(SparseMatrix K) {
  GeneralizedProblem p;
  p.M.resize(K.rows(), K.cols());
  p.M.setIdentity();
  p.K = std::move(K);
  return p;
}

}  // namespace chladni::test
