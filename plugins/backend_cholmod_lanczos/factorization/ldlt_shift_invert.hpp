#pragma once
// The indefinite factorization of spectrum slicing (slicing/spectrum_slicing.hpp): K − σM at a
// shift σ inside the spectrum, factored as LDLᵀ by CHOLMOD's simplicial method, which gives both
// the shift-invert solves and, by Sylvester's law of inertia, the number of eigenvalues below σ
// (the negative entries of D). One symbolic analysis serves every shift, since K − σM keeps the
// pattern of K and M.
//
// CHOLMOD does not pivot: a shift within rounding of an eigenvalue gives a tiny pivot, which is
// reported (`singular`) so that the caller moves σ. At shifts in the gaps of the spectrum, as the
// slicing places them, the unpivoted factor measured accurate (exact inertia, backward error
// ≤ 1e-12 on the fixed sheet up to 300²); sequential MUMPS, which pivots, factors 2-3x faster
// but would add a library and its MPI stand-in to every process (docs/performance.md, "Spectrum
// slicing").
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "chladni/generalized_problem.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni::cholmod_lanczos {

class LdltShiftInvert {
 public:
  /// Keeps references to K and M; they must outlive the operator. `scale` is the spectrum's
  /// (a typical Kᵢᵢ/Mᵢᵢ), against which a shift's distance to an eigenvalue is judged.
  LdltShiftInvert(const SparseMatrix& K, const SparseMatrix& M, double scale);
  ~LdltShiftInvert();
  LdltShiftInvert(const LdltShiftInvert&) = delete;
  LdltShiftInvert& operator=(const LdltShiftInvert&) = delete;

  /// Factors K − σM and counts its negative pivots. `singular` when CHOLMOD fails, a pivot is
  /// tiny, or σ lies within 1e-8 (relative) of an eigenvalue, where the count is not to be
  /// trusted; the solves must not be used then.
  InertiaCount factor(double sigma);
  /// Y = (K − σM)⁻¹ X for the σ last factored.
  void solve_block(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) const;

  double shift() const { return sigma_; }
  /// e.g. "CHOLMOD simplicial LDLᵀ, AMD ordering, nnz(L) = 1.2e6".
  const std::string& description() const { return description_; }

 private:
  struct Factor;  // keeps CHOLMOD's headers out of this one
  bool near_eigenvalue(double sigma) const;

  const SparseMatrix& K_;
  const SparseMatrix& M_;
  double scale_;
  std::unique_ptr<Factor> factor_;
  double sigma_ = 0;
  std::string description_;
};

}  // namespace chladni::cholmod_lanczos
