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

bool in_range(double magnitude) {
  return magnitude >= kSmallestScale && magnitude <= kLargestScale;
}

using RowSpan = std::pair<long long, long long>;

// The first entry in rows [first, last) of A that is not finite or, being nonzero, is outside
// the representable range.
std::optional<ScaleProblem> bad_entry(const SparseMatrix& A, RowSpan rows, char matrix) {
  using Kind = ScaleProblem::Kind;
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (it.row() < rows.first || it.row() >= rows.second) continue;
      const double v = it.value();
      if (!std::isfinite(v)) return ScaleProblem{Kind::NotFinite, matrix, it.row(), j, v};
      if (v != 0 && !in_range(std::fabs(v)))
        return ScaleProblem{Kind::EntryOutOfRange, matrix, it.row(), j, v};
    }
  return std::nullopt;
}

// K_ii/M_ii outside the range: a stiffness too large for the mass blames K, a mass too large for
// the stiffness blames M. A node without stiffness (K_ii = 0) is a free mode, not a problem.
std::optional<ScaleProblem> bad_ratio(const GeneralizedProblem& p, Eigen::Index i) {
  using Kind = ScaleProblem::Kind;
  const double k = p.K.coeff(i, i), m = p.M.coeff(i, i);
  if (k == 0) return std::nullopt;
  const double ratio = std::fabs(k) / m;
  if (ratio > kLargestScale) return ScaleProblem{Kind::RatioTooLarge, 'K', i, i, ratio};
  if (ratio < kSmallestScale) return ScaleProblem{Kind::RatioTooSmall, 'M', i, i, ratio};
  return std::nullopt;
}

}  // namespace

std::optional<ScaleProblem> first_ill_scaled(
    const GeneralizedProblem& p, const std::optional<std::pair<long long, long long>>& rows) {
  const RowSpan owned = rows.value_or(RowSpan{0, p.unknowns()});
  if (auto bad = bad_entry(p.K, owned, 'K')) return bad;
  if (auto bad = bad_entry(p.M, owned, 'M')) return bad;
  for (Eigen::Index i = owned.first; i < owned.second; ++i)
    if (auto bad = bad_ratio(p, i)) return bad;
  return std::nullopt;
}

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
