#pragma once
// Checks shared by the backend tests: the worst residual of a solver result and the worst
// relative eigenvalue error against a reference.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>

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

}  // namespace chladni::test
