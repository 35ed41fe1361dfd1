#include "backend_cholmod_lanczos/factorization/cholesky_shift_invert.hpp"

#include <fmt/format.h>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <limits>
#include <system_error>

#include "backend_cholmod_lanczos/factorization/cholmod_view.hpp"
#include "backend_cholmod_lanczos/factorization/supernodal_solve.hpp"
#include "backend_cholmod_lanczos/factorization/worker_team.hpp"
#include "chladni/blas_threads.hpp"

namespace chladni::cholmod_lanczos {
namespace {

/// Eigen's CHOLMOD wrapper, opened up for the factor itself, which our block solves walk.
class CholmodLLT : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
 public:
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};
using EigenLLT = Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower>;
using EigenLDLT = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>;

const char* ordering_name(int cholmod_ordering) {
  switch (cholmod_ordering) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "AMD";
    case CHOLMOD_METIS:
      return "METIS";
    case CHOLMOD_NESDIS:
      return "NESDIS";
    case CHOLMOD_COLAMD:
      return "COLAMD";
    default:
      return "?";
  }
}

/// Restricts CHOLMOD to one ordering method; "auto" keeps CHOLMOD's own strategy (AMD, and
/// METIS as well when AMD's fill-in is poor, keeping the better one).
///
/// The solves are memory-bound and cost about the same whatever the ordering, so the cheap AMD
/// analysis wins, and CHOLMOD's automatic strategy picks AMD on a lattice. Hence "auto" is the
/// default, and CHOLMOD supernodal the default factorization: Eigen's simplicial LLᵀ factors
/// several times slower (measurements: docs/performance.md, "Inside the cholmod_lanczos backend").
void configure_ordering(cholmod_common& c, FactorOrdering ordering) {
  c.print = 0;  // failures are reported in the SolverResult, not on stderr
  if (ordering == FactorOrdering::Auto) return;
  c.nmethods = 1;
  c.method[0].ordering = ordering == FactorOrdering::Amd     ? CHOLMOD_AMD
                         : ordering == FactorOrdering::Metis ? CHOLMOD_METIS
                                                             : CHOLMOD_NESDIS;
  c.postorder = 1;
}

template <class Solver>
void apply(const Solver& solver, Eigen::Index n, const double* x, double* y) {
  Eigen::Map<Eigen::VectorXd>(y, n) = solver.solve(Eigen::Map<const Eigen::VectorXd>(x, n));
}

/// Below this many flops (CHOLMOD's count after the analysis) the factorization runs the BLAS on
/// one thread: a second one gains nothing on a small factorization, and OpenBLAS's spinning
/// threads make it many times slower on a loaded machine. From 300² on (above this count) two
/// threads pay (measurements: docs/performance.md, "Inside the cholmod_lanczos backend").
constexpr double kThreadedFactorFlops = 2e8;

/// Eigen's LDLᵀ does not pivot: a zero or non-finite pivot means σ is (numerically) an eigenvalue.
bool usable_pivots(const EigenLDLT& ldlt) {
  const Eigen::VectorXd d = ldlt.vectorD();
  return d.allFinite() && (d.array() != 0.0).all();
}

/// CHOLMOD's status codes (cholmod.h) in words, with what a user can do about each.
std::string cholmod_failure(int status) {
  const char* cause = "an internal error";
  const char* remedy = "try solver.options.factorization: simplicial";
  if (status == CHOLMOD_OUT_OF_MEMORY || status == CHOLMOD_TOO_LARGE) {
    cause = status == CHOLMOD_TOO_LARGE ? "a factor too large to index" : "no memory left";
    remedy = "use a smaller lattice, or the slepc backend under mpirun";
  } else if (status == CHOLMOD_INVALID) {
    cause = "an invalid matrix";
    remedy = "report this as a chladni bug with the scenario";
  }
  return fmt::format(
      "the sparse Cholesky factorization of K − σM (CHOLMOD) failed with {} (CHOLMOD status "
      "{}); {}",
      cause, status, remedy);
}

}  // namespace

struct SymbolicCache::State {
  std::shared_ptr<CholmodLLT> cholmod;  // analysed for `outer`/`inner` with `ordering`
  std::vector<SparseMatrix::StorageIndex> outer, inner;
  FactorOrdering ordering = FactorOrdering::Auto;

  bool matches(const SparseMatrix& A, FactorOrdering o) const {
    return cholmod && o == ordering && outer.size() == std::size_t(A.cols() + 1) &&
           inner.size() == std::size_t(A.nonZeros()) &&
           std::equal(outer.begin(), outer.end(), A.outerIndexPtr()) &&
           std::equal(inner.begin(), inner.end(), A.innerIndexPtr());
  }
  void keep(const std::shared_ptr<CholmodLLT>& f, const SparseMatrix& A, FactorOrdering o) {
    cholmod = f, ordering = o;
    outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.cols() + 1);
    inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  }
};

SymbolicCache::SymbolicCache() : state(std::make_unique<State>()) {}
SymbolicCache::~SymbolicCache() = default;

struct CholeskyShiftInvert::Factors {
  std::shared_ptr<CholmodLLT> cholmod;
  std::unique_ptr<SupernodalSolve> fast;  // our block solves on cholmod's factor, when possible
  std::unique_ptr<EigenLLT> llt;
  std::unique_ptr<EigenLDLT> ldlt;
};

CholeskyShiftInvert::CholeskyShiftInvert(const SparseMatrix& K, const SparseMatrix& M,
                                         FactorSettings settings, SymbolicCache* cache, int threads)
    : K_(K), M_(M), settings_(settings), cache_(cache), threads_(threads) {}

CholeskyShiftInvert::~CholeskyShiftInvert() = default;

void CholeskyShiftInvert::set_shift(double sigma, ProgressReporter* progress) {
  if (sigma_ && *sigma_ == sigma) return;
  const ProgressPhase phase(progress, "factorization");
  sigma_ = sigma;
  factors_ = std::make_unique<Factors>();
  error_.clear();
  // A lives only during the factorization: the factors own their data, and at 10⁶ unknowns A
  // is worth 60 MB.
  const SparseMatrix A = K_ - sigma * M_;
  ok_ = factor_llt(A, phase) || factor_ldlt(A);
  if (!ok_ && error_.empty())
    error_ = fmt::format("K - σM cannot be factored at σ = {} (σ is an eigenvalue?)", sigma);
}

bool CholeskyShiftInvert::factor_llt(const SparseMatrix& A, const ProgressPhase& phase) {
  if (settings_.method == FactorMethod::Simplicial) {
    factors_->llt = std::make_unique<EigenLLT>(A);
    description_ = "Eigen simplicial LLᵀ, AMD ordering";
    if (factors_->llt->info() == Eigen::Success) return true;
    factors_->llt.reset();
    return false;
  }
  const bool reuse = cache_ && cache_->state->matches(A, settings_.ordering);
  if (cache_ && !reuse) cache_->state->cholmod.reset();  // never two factors at once
  auto& f = factors_->cholmod = reuse ? cache_->state->cholmod : std::make_shared<CholmodLLT>();
  reused_ = reuse;
  if (reuse) {
    ++cache_->reuses;
  } else {
    configure_ordering(f->cholmod(), settings_.ordering);
    f->analyzePattern(A);
  }
  if (phase)
    phase.status(fmt::format("{}nnz(L) ≈ {:.3g}, {:.3g} Gflop", reuse ? "analysis reused; " : "",
                             f->cholmod().lnz, f->cholmod().fl / 1e9));
  std::optional<ScopedBlasThreads> one_thread;  // small factors: see kThreadedFactorFlops
  if (f->cholmod().fl < kThreadedFactorFlops) one_thread.emplace(1);
  if (f->cholmod().status >= CHOLMOD_OK) f->factorize(A);
  one_thread.reset();
  if (cache_ && !reuse && f->cholmod().status >= CHOLMOD_OK)
    cache_->state->keep(f, A, settings_.ordering);
  const cholmod_common& c = f->cholmod();
  if (c.status < CHOLMOD_OK) {  // out of memory or a CHOLMOD error, not an indefinite matrix
    error_ = cholmod_failure(c.status);
    factors_->cholmod.reset();
    if (cache_) cache_->state->cholmod.reset();
    return false;
  }
  description_ = fmt::format("CHOLMOD supernodal LLᵀ, {} ordering, nnz(L) = {:.3g}",
                             ordering_name(c.method[c.selected].ordering), c.lnz);
  if (f->info() == Eigen::Success) {
    choose_solves(f->factor());
    return true;
  }
  factors_->cholmod.reset();
  return false;
}

/// Our block solves on the factor, unless solve: cholmod asks for CHOLMOD's, or they cannot
/// serve it; then CHOLMOD's cholmod_solve (through Eigen's wrapper) does, and the description
/// says so.
void CholeskyShiftInvert::choose_solves(const cholmod_factor* factor) {
  const char* why = nullptr;
  if (settings_.solves == TriangularSolves::Cholmod) {
    why = "solve: cholmod";
  } else if (const auto view = supernodal_view(factor)) {
    try {
      factors_->fast = std::make_unique<SupernodalSolve>(*view, default_team_size(threads_));
    } catch (const std::system_error&) {  // no threads to be had
      factors_->fast.reset();
      why = "no threads for chladni's supernodal solves";
    }
  } else {
    why = "a factor chladni's supernodal solves cannot read";
  }
  if (why) description_ += fmt::format("; CHOLMOD's own triangular solves ({})", why);
}

bool CholeskyShiftInvert::factor_ldlt(const SparseMatrix& A) {
  if (!error_.empty()) return false;  // CHOLMOD ran out of memory: LDLᵀ would not do better
  auto& f = factors_->ldlt = std::make_unique<EigenLDLT>(A);
  description_ = "Eigen simplicial LDLᵀ, AMD ordering (K - σM is indefinite)";
  if (f->info() == Eigen::Success && usable_pivots(*f)) return true;
  factors_->ldlt.reset();
  return false;
}

void CholeskyShiftInvert::perform_op(const double* x, double* y) const {
  const Eigen::Index n = rows();
  if (!ok_) {  // never factored: a caller error, answered with NaN rather than a crash
    std::fill(y, y + n, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (factors_->fast)
    factors_->fast->solve(x, y);
  else if (factors_->cholmod)
    apply(*factors_->cholmod, n, x, y);
  else if (factors_->llt)
    apply(*factors_->llt, n, x, y);
  else
    apply(*factors_->ldlt, n, x, y);
}

}  // namespace chladni::cholmod_lanczos

namespace chladni::cholmod_lanczos {

void CholeskyShiftInvert::solve_block(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) const {
  if (!ok_) {
    Y.setConstant(X.rows(), X.cols(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (factors_->fast)
    factors_->fast->solve(X, Y);
  else if (factors_->cholmod)
    Y = factors_->cholmod->solve(X);
  else if (factors_->llt)
    Y = factors_->llt->solve(X);
  else
    Y = factors_->ldlt->solve(X);
}

}  // namespace chladni::cholmod_lanczos
