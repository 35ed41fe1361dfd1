#include "backend_cholmod_lanczos/factorization/ldlt_shift_invert.hpp"

#include <fmt/format.h>

#include <Eigen/CholmodSupport>
#include <chrono>
#include <cmath>
#include <limits>

#include "backend_cholmod_lanczos/factorization/inertia.hpp"
#include "chladni/stopwatch.hpp"

namespace chladni::cholmod_lanczos {
namespace {

/// Eigen's wrapper of CHOLMOD's simplicial LDLᵀ (final_ll = 0: D is kept), opened up for D.
class CholmodLDLT : public Eigen::CholmodSimplicialLDLT<SparseMatrix, Eigen::Lower> {
 public:
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};

/// σ nearer an eigenvalue than this (relative to |σ| and the typical Kᵢᵢ/Mᵢᵢ) is moved: within
/// about 1e-12 the signs of D are left to rounding (the factorization's backward error, measured
/// ≤ 1e-12 on the fixed sheet: docs/performance.md, "Spectrum slicing"), and up to here the huge
/// ν = 1/(λ − σ) of that eigenvalue limits the other residuals (7e-9 at 1e-9).
constexpr double kNearEigenvalue = 1e-8;

}  // namespace

struct LdltShiftInvert::Factor {
  CholmodLDLT ldlt;
  Eigen::Index pattern_nonzeros = -1;  ///< nnz(K − σM) of the analysed pattern; -1: none yet
  bool usable = false;
};

LdltShiftInvert::LdltShiftInvert(const SparseMatrix& K, const SparseMatrix& M, double scale)
    : K_(K), M_(M), scale_(scale), factor_(std::make_unique<Factor>()) {}

LdltShiftInvert::~LdltShiftInvert() = default;

InertiaCount LdltShiftInvert::factor(double sigma) {
  const auto start = std::chrono::steady_clock::now();
  sigma_ = sigma;
  Factor& f = *factor_;
  // K − σM keeps the union of the patterns of K and M (Eigen stores computed zeros), so the
  // analysis of the first shift serves the others; the check guards against one that does not.
  const SparseMatrix A = K_ - sigma * M_;
  if (f.pattern_nonzeros != A.nonZeros()) {
    f.ldlt.cholmod().print = 0;
    f.ldlt.analyzePattern(A);
    f.pattern_nonzeros = A.nonZeros();
  }
  f.ldlt.factorize(A);
  const cholmod_common& c = f.ldlt.cholmod();
  const cholmod_factor* L = f.ldlt.factor();
  InertiaCount out;
  if (c.status < CHOLMOD_OK || !L || L->is_ll || L->is_super) {
    out.singular = true;
    out.method = fmt::format("CHOLMOD simplicial LDLᵀ failed (status {})", c.status);
  } else {
    out = count_negative_pivots(*L, A);
    description_ = fmt::format("CHOLMOD simplicial LDLᵀ, nnz(L) = {:.3g}", c.lnz);
    out.method = description_;
  }
  f.usable = !out.singular;
  if (f.usable && near_eigenvalue(sigma)) {
    out.singular = true;
    f.usable = false;
  }
  out.seconds = seconds_since(start);
  return out;
}

/// Whether σ lies within kNearEigenvalue of an eigenvalue. An unpivoted LDLᵀ need not show that
/// as a tiny pivot (the closed form's eigenvalue as σ gave none), so two steps of inverse
/// iteration estimate the largest |ν| = 1/|λ − σ| of (K − σM)⁻¹M instead.
bool LdltShiftInvert::near_eigenvalue(double sigma) const {
  const Eigen::Index n = K_.rows();
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = std::sin(1.0 + 0.7 * static_cast<double>(i));
  const Eigen::MatrixXd y1 = factor_->ldlt.solve(Eigen::MatrixXd(M_ * x));
  const Eigen::MatrixXd y2 = factor_->ldlt.solve(Eigen::MatrixXd(M_ * y1));
  const double nu = y2.norm() / std::max(y1.norm(), 1e-300);
  const double scale = std::max(std::fabs(sigma), scale_);
  return !std::isfinite(nu) || nu * kNearEigenvalue * scale > 1;
}

void LdltShiftInvert::solve_block(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) const {
  if (!factor_->usable) {  // a caller error, answered with NaN rather than a crash
    Y.setConstant(X.rows(), X.cols(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  Y = factor_->ldlt.solve(X);
}

}  // namespace chladni::cholmod_lanczos
