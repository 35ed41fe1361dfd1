#include "chladni/finite_check.hpp"

#include <fmt/format.h>

#include <cmath>

namespace chladni {
namespace {

// The first mode (1-based) whose eigenvalue or vector holds a non-finite value; 0 if none.
Eigen::Index first_bad_mode(const SolverResult& r) {
  for (Eigen::Index k = 0; k < r.eigenvalues.size(); ++k)
    if (!std::isfinite(r.eigenvalues[k])) return k + 1;
  for (Eigen::Index k = 0; k < r.vectors.cols(); ++k)
    if (!r.vectors.col(k).allFinite()) return k + 1;
  return 0;
}

}  // namespace

void reject_non_finite(SolverResult& solved) {
  const Eigen::Index bad = first_bad_mode(solved);
  if (bad == 0) return;
  const bool value =
      bad <= solved.eigenvalues.size() && !std::isfinite(solved.eigenvalues[bad - 1]);
  solved.message = fmt::format(
      "the solver returned a non-finite {} for mode {}{}; K or M is ill-posed (check for zero or "
      "huge stiffness and mass)",
      value ? "eigenvalue" : "mode shape", bad,
      solved.message.empty() ? "" : " (" + solved.message + ")");
  solved.status = SolveStatus::Failed;
  solved.converged = 0;
  solved.eigenvalues.resize(0);
  solved.vectors.resize(0, 0);
  solved.residuals.clear();
}

}  // namespace chladni
