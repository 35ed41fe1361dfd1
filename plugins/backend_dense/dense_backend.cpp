#include "backend_dense/dense_backend.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>

namespace chladni {
namespace {

constexpr long long kDefaultMaxUnknowns = 6000;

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

long long max_unknowns_option(const ParamSet& options) {
  return options.has("max_unknowns") ? options.integer("max_unknowns") : kDefaultMaxUnknowns;
}

/// Sylvester's count from Eigen's dense LDLᵀ (diagonal pivoting, a congruence like any other):
/// independent of the eigensolver it checks.
InertiaCount dense_inertia(const GeneralizedProblem& problem, double sigma) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::MatrixXd A = Eigen::MatrixXd(problem.K) - sigma * Eigen::MatrixXd(problem.M);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  const Eigen::VectorXd d = ldlt.vectorD();
  InertiaCount out;
  out.method = "Eigen dense LDLᵀ";
  // P A Pᵀ = L D Lᵀ: a pivot is judged against its own row's diagonal entry, so that one stiff
  // spring's row does not make every other pivot look tiny.
  const Eigen::VectorXd diagonal = ldlt.transpositionsP() * A.diagonal();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i]) || std::abs(d[i]) <= 1e-13 * std::abs(diagonal[i]))
      out.singular = true;
    if (d[i] < 0) ++out.below;
  }
  if (ldlt.info() != Eigen::Success) out.singular = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

class DenseBackend : public SolverBackend {
 public:
  std::optional<InertiaCount> count_below(const GeneralizedProblem& problem,
                                          const SolverRequest& request, double sigma) override {
    if (problem.unknowns() > max_unknowns_option(request.options)) return std::nullopt;
    return dense_inertia(problem, sigma);
  }

  SolverResult solve(const GeneralizedProblem& problem, const SolverRequest& request) override {
    const long long n = problem.unknowns();
    const long long limit = max_unknowns_option(request.options);
    if (n > limit)
      return failed(fmt::format(
          "the dense backend is limited to {} unknowns (solver.options.max_unknowns) but the "
          "problem has {}; use the sparse 'eigen' backend (solver.backend: eigen)",
          limit, n));
    try {
      return solve_dense(problem, request);
    } catch (const std::bad_alloc&) {
      return failed(fmt::format(
          "the dense backend ran out of memory for the dense copies of K and M ({} unknowns); "
          "use the sparse 'eigen' backend (solver.backend: eigen)",
          n));
    } catch (const std::exception& e) {
      return failed(fmt::format(
          "the dense backend's eigensolver (Eigen) stopped with an error; this happens when "
          "stiffness and mass span too many orders of magnitude (rescale the units). Eigen "
          "said: {}",
          e.what()));
    }
  }
};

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

BackendEntry dense_backend_entry() {
  BackendEntry e;
  e.name = "dense";
  e.description = "dense generalized eigensolver (Eigen), every mode exactly; small problems only";
  e.schema.integer("max_unknowns", "refuse problems with more unknowns (memory grows as n^2)")
      .at_least(1)
      .otherwise(kDefaultMaxUnknowns);
  e.factory = [] { return std::make_unique<DenseBackend>(); };
  return e;
}

}  // namespace chladni
