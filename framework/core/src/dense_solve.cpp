#include "chladni/dense_solve.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace chladni {
namespace {

/// Indices of the `count` eigenvalues to return: the lowest, or those nearest a requested shift,
/// in ascending order of λ either way.
std::vector<Eigen::Index> selected_modes(const Eigen::VectorXd& lambda, Eigen::Index count,
                                         const std::optional<double>& shift) {
  std::vector<Eigen::Index> idx(static_cast<std::size_t>(lambda.size()));
  std::iota(idx.begin(), idx.end(), Eigen::Index{0});
  if (shift) {
    std::stable_sort(idx.begin(), idx.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(lambda[a] - *shift) < std::abs(lambda[b] - *shift);
    });
  }
  idx.resize(static_cast<std::size_t>(count));
  std::sort(idx.begin(), idx.end());  // Eigen returns λ ascending, so index order is λ order
  return idx;
}

SolverResult failed(std::string message) {
  SolverResult r;
  r.status = SolveStatus::Failed;
  r.message = std::move(message);
  return r;
}

}  // namespace

SolverResult solve_dense(const GeneralizedProblem& problem, const SolverRequest& request) {
  const Eigen::Index n = problem.unknowns();
  if (n == 0) return failed("the problem has no unknowns (every node is fixed)");
  if (request.modes < 1) return failed(fmt::format("modes must be >= 1 (got {})", request.modes));

  const auto start = std::chrono::steady_clock::now();
  const Eigen::MatrixXd K = Eigen::MatrixXd(problem.K);
  const Eigen::MatrixXd M = Eigen::MatrixXd(problem.M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  if (eig.info() != Eigen::Success)
    return failed("the dense eigensolver failed (is M positive definite?)");

  SolverResult r;
  const Eigen::Index count = std::min<Eigen::Index>(request.modes, n);
  const auto idx = selected_modes(eig.eigenvalues(), count, request.shift);
  r.eigenvalues = eig.eigenvalues()(idx);
  r.vectors = eig.eigenvectors()(Eigen::all, idx);  // Ax_lBx gives M-orthonormal vectors
  r.converged = static_cast<int>(count);
  r.status = SolveStatus::Converged;
  if (count < request.modes)
    r.message = fmt::format("{} modes requested but the problem has only {} unknowns; returned all",
                            request.modes, n);
  r.iterations = 1;
  r.method = "dense generalized eigensolver (Eigen)";
  r.shift = request.shift.value_or(0.0);
  r.factorization_seconds = elapsed.count();
  return r;
}

}  // namespace chladni
