#include "backend_dense/dense_backend.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "chladni/dense_solve.hpp"

namespace chladni {
namespace {

constexpr long long kDefaultMaxUnknowns = 6000;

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

  std::optional<std::string> refusal(long long unknowns,
                                     const SolverRequest& request) const override {
    const long long limit = max_unknowns_option(request.options);
    if (unknowns <= limit) return std::nullopt;
    return fmt::format(
        "the dense backend is limited to {} unknowns (solver.options.max_unknowns) but the "
        "problem has {}; use the sparse 'eigen' backend (solver.backend: eigen)",
        limit, unknowns);
  }

  SolverResult solve(const GeneralizedProblem& problem, const SolverRequest& request) override {
    const long long n = problem.unknowns();
    if (auto refused = refusal(n, request)) return SolverResult::failure(*refused);
    try {
      return solve_dense(problem, request);
    } catch (const std::bad_alloc&) {
      return SolverResult::failure(fmt::format(
          "the dense backend ran out of memory for the dense copies of K and M ({} unknowns); "
          "use the sparse 'eigen' backend (solver.backend: eigen)",
          n));
    } catch (const std::exception& e) {
      return SolverResult::failure(fmt::format(
          "the dense backend's eigensolver (Eigen) stopped with an error; this happens when "
          "stiffness and mass span too many orders of magnitude (rescale the units). Eigen "
          "said: {}",
          e.what()));
    }
  }
};

}  // namespace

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
