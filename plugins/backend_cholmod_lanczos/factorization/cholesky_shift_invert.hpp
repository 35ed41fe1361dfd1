#pragma once
// The shift-invert operator y = (K - σM)⁻¹ x that Spectra's SymGEigsShiftSolver iterates with:
// K - σM is factored once, in set_shift, and every application is a pair of triangular solves.
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>

#include "chladni/generalized_problem.hpp"
#include "chladni/progress.hpp"

struct cholmod_factor_struct;

namespace chladni::cholmod_lanczos {

enum class FactorMethod { Cholmod, Simplicial };
enum class FactorOrdering { Auto, Amd, Metis, Nesdis };
/// The triangular solves on CHOLMOD's supernodal factor: chladni's block kernels
/// (supernodal_solve.hpp), or CHOLMOD's own cholmod_solve, for comparison and as a fallback.
enum class TriangularSolves { Kernels, Cholmod };

/// How K − σM is factored and solved: solver.options.factorization, ordering and solve.
struct FactorSettings {
  FactorMethod method = FactorMethod::Cholmod;
  FactorOrdering ordering = FactorOrdering::Auto;
  TriangularSolves solves = TriangularSolves::Kernels;  ///< only for FactorMethod::Cholmod
};

/// What a backend keeps between solves of pencils with one sparsity pattern (a sweep's points):
/// CHOLMOD's symbolic analysis (ordering and supernodes), so the next factorization is numeric
/// only. Opaque here, to keep CHOLMOD's headers out of this one.
class SymbolicCache {
 public:
  SymbolicCache();
  ~SymbolicCache();
  SymbolicCache(const SymbolicCache&) = delete;
  SymbolicCache& operator=(const SymbolicCache&) = delete;
  struct State;
  std::unique_ptr<State> state;
  int reuses = 0;  ///< factorizations that skipped the analysis
};

class CholeskyShiftInvert {
 public:
  using Scalar = double;  // required by Spectra

  /// Keeps references to K and M; they must outlive the operator.
  /// With a cache, a CHOLMOD analysis of the same pattern and ordering is reused, and this
  /// one's is kept for the next operator.
  CholeskyShiftInvert(const SparseMatrix& K, const SparseMatrix& M, FactorSettings settings,
                      SymbolicCache* cache = nullptr, int threads = 0);
  ~CholeskyShiftInvert();
  CholeskyShiftInvert(const CholeskyShiftInvert&) = delete;
  CholeskyShiftInvert& operator=(const CholeskyShiftInvert&) = delete;

  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }

  /// Factors K - σM: LLᵀ, or LDLᵀ when LLᵀ fails because σ lies inside the spectrum. Does nothing
  /// when already factored at this σ, because Spectra's constructor calls it once more.
  /// `progress` (optional) sees the phase "factorization", with the factor's size once CHOLMOD's
  /// analysis has estimated it.
  void set_shift(double sigma, ProgressReporter* progress = nullptr);
  /// y = (K - σM)⁻¹ x.
  void perform_op(const double* x, double* y) const;
  /// Y = (K - σM)⁻¹ X for a block of right-hand sides at once: one pass over the factor serves
  /// them all, which is what makes the block method cheaper per vector (block_lanczos.hpp).
  void solve_block(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) const;

  bool ok() const { return ok_; }
  /// Why the factorization failed, when !ok().
  const std::string& error() const { return error_; }
  /// Which factorization is in use, e.g. "CHOLMOD supernodal LLᵀ, METIS ordering", and when
  /// CHOLMOD's own solves serve its factor, that too.
  const std::string& description() const { return description_; }
  /// Whether the factorization reused the cache's symbolic analysis.
  bool reused_analysis() const { return reused_; }

 private:
  struct Factors;  // the factorization objects; keeps CHOLMOD's headers out of this one
  bool factor_llt(const SparseMatrix& A, const ProgressPhase& phase);
  bool factor_ldlt(const SparseMatrix& A);
  void choose_solves(const cholmod_factor_struct* factor);

  const SparseMatrix& K_;
  const SparseMatrix& M_;
  FactorSettings settings_;
  SymbolicCache* cache_;
  int threads_;  ///< SolverRequest::threads: 0 = the BLAS's count or the cores
  std::unique_ptr<Factors> factors_;
  std::optional<double> sigma_;
  bool ok_ = false;
  bool reused_ = false;
  std::string error_;
  std::string description_;
};

}  // namespace chladni::cholmod_lanczos
