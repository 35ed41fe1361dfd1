#pragma once
// The guards against numbers double precision cannot carry through a solve. On the way in, the
// assembled pencil must keep its entries and its eigenvalue scale inside a range where the
// solvers' products neither overflow nor underflow (an input error, found by `chladni check`
// too). On the way out, a backend that returned NaN or infinity (an ill-posed pencil, a
// breakdown) fails the solve instead of writing such numbers.
#include <optional>
#include <utility>

#include "chladni/generalized_problem.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

/// Every nonzero entry of K and M, and every ratio K_ii/M_ii with K_ii ≠ 0, must lie within
/// [kSmallestScale, kLargestScale] in magnitude. K_ii/M_ii is the Rayleigh quotient of a unit
/// vector, so the largest eigenvalue is at least the largest ratio; for a positive
/// semi-definite K (|K_ij| ≤ √(K_ii K_jj)) and lumped M it is at most the row's nonzero count
/// times it. Solvers square eigenvalues, entries and residuals (norms, Lanczos recurrences,
/// shift-invert's 1/λ): with every such number within 1e±150 a square stays within 1e±300,
/// inside double's normal range [2.2e-308, 1.8e308] with room for sums of 1e8 terms. Beyond
/// it, Spectra's tridiagonal solve fails and block Lanczos returns NaN.
inline constexpr double kLargestScale = 1e150;
inline constexpr double kSmallestScale = 1e-150;

/// What breaks the bounds above, at one entry of the pencil (unknowns numbered as in K).
struct ScaleProblem {
  enum class Kind { NotFinite, EntryOutOfRange, RatioTooLarge, RatioTooSmall };
  Kind kind = Kind::NotFinite;
  char matrix = 'K';  ///< 'K' or 'M': the matrix whose entry is to blame
  Eigen::Index row = 0, col = 0;
  double value = 0;  ///< the entry, or K_ii/M_ii for a ratio
};

/// The first entry of rows [first, last) of K or M (all rows without `rows`) that breaks the
/// bounds, or nullopt when the pencil is representable. Row i's mass M_ii must already be
/// positive (the assembler checks that first).
std::optional<ScaleProblem> first_ill_scaled(
    const GeneralizedProblem& p, const std::optional<std::pair<long long, long long>>& rows);

/// Marks `solved` failed, with a message naming the first bad value, and drops its eigenvalues
/// and vectors, when any of them is not finite; leaves a finite result untouched.
void reject_non_finite(SolverResult& solved);

}  // namespace chladni
