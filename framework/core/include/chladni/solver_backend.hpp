#pragma once
// The solver backend interface: a backend gets K and M and returns the lowest modes.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "chladni/generalized_problem.hpp"
#include "chladni/parameter.hpp"
#include "chladni/problem_size.hpp"
#include "chladni/progress.hpp"

namespace chladni {

/// Eigenvalues λ in [lower, upper): a band of the spectrum (solver.min_frequency_hz and
/// max_frequency_hz), every eigenvalue in it and none below it.
struct EigenvalueInterval {
  double lower = 0;
  double upper = 0;
};

/// What a run asks of a backend.
struct SolverRequest {
  int modes = 20;  ///< number of lowest modes wanted
  /// A band instead of the lowest `modes`: a backend that can solve for one returns exactly its
  /// eigenvalues (`modes` is then their count) and sets SolverResult::interval_solved; the
  /// others return the lowest `modes` as usual.
  std::optional<EigenvalueInterval> interval;
  std::optional<double> shift;  ///< σ for shift-invert; nullopt = chosen below the spectrum
  double tolerance = 1e-10;     ///< relative tolerance on the Ritz values
  int max_iterations = 1000;    ///< restarts (Krylov) or sweeps
  std::uint64_t seed = 1;       ///< seed of the start vector
  std::string start_vector = "random";  ///< "random" (seeded) or "ones" (MATLAB's default)
  double start_scale = 1.0;  ///< multiplies the start vector (the seed's Figure 16 experiment)
  /// Modes of a nearby problem (the previous point of a sweep), unknowns × k; empty: none. The
  /// start vector then leans towards them (make_start_vector), which saves Lanczos restarts.
  Eigen::MatrixXd start_basis;
  ParamSet options;  ///< backend-specific options, validated against its schema
  /// Backend options from the command line, as tokens (e.g. "-eps_tol", "1e-12"); applied after
  /// `options`, so the command line wins. Backends without such options ignore them.
  std::vector<std::string> backend_arguments;
  /// 0 for a first solve; k > 0 for the k-th solve after the completeness check (completeness.hpp)
  /// counted a different number of eigenvalues than were found. A backend then searches more
  /// thoroughly (a wider block, a larger basis); `modes` and `seed` are already raised.
  int recovery = 0;
  /// Threads the backend's own parallel kernels may use for this solve; 0 = no limit (the
  /// backend follows the BLAS's count, or the cores). A parallel sweep asks for 1 per worker, so
  /// that jobs × threads never exceeds the cores.
  int threads = 0;
  /// Where the backend may report its factorization and iteration (progress.hpp); nullptr:
  /// nobody is watching. Not owned; outlives the solve.
  ProgressReporter* progress = nullptr;
};

/// The inertia of K − σM: by Sylvester's law (M positive definite) the number of eigenvalues of
/// (K, M) below σ, the negative pivots of an LDLᵀ factorization. It proves that a solve missed no
/// mode below σ (completeness.hpp).
struct InertiaCount {
  long long below = 0;    ///< eigenvalues of (K, M) below σ
  bool singular = false;  ///< a zero or tiny pivot: σ is (numerically) an eigenvalue; move it
  std::string method;     ///< e.g. "CHOLMOD simplicial LDLᵀ, nnz(L) = 1.2e6"
  double seconds = 0;
};

/// How a solve ended; a backend reports non-convergence here, never by throwing.
enum class SolveStatus { Converged, NotConverged, Failed };

/// What a backend returns: the converged lowest modes and how it got them.
struct SolverResult {
  /// A failed solve: what happened, for the user, and the shift it was at.
  static SolverResult failure(std::string message, double shift = 0) {
    SolverResult r;
    r.message = std::move(message);
    r.shift = shift;
    return r;
  }

  Eigen::VectorXd eigenvalues;  ///< ascending λ = ω²
  Eigen::MatrixXd vectors;      ///< one column per mode, M-normalised
  int converged = 0;
  SolveStatus status = SolveStatus::Failed;
  std::string message;       ///< what happened, for the user, when not converged or failed
  int iterations = 0;        ///< restarts or sweeps
  long long operations = 0;  ///< operator applications (solves), when known
  double shift = 0;          ///< the shift actually used
  double factorization_seconds = 0;
  double iteration_seconds = 0;
  /// What the backend reused from its previous solve (e.g. "symbolic factorization"); empty:
  /// nothing.
  std::string reused;
  /// Eigenvalues of the pencil below the first one returned: mode k of this result (from 0) is
  /// mode first_index + k + 1 of the pencil. 0 unless a band was solved for (interval).
  long long first_index = 0;
  bool interval_solved = false;  ///< SolverRequest::interval was solved for, not ignored
  /// A count of the solve's own factorization (spectrum slicing): `below` eigenvalues of the
  /// pencil lie below `shift`, and every one of them from first_index on is in `eigenvalues`.
  /// The completeness check takes it instead of a count of its own (completeness.hpp).
  struct OwnCount {
    double shift = 0;
    InertiaCount count;
  };
  std::optional<OwnCount> own_count;
  /// How the modes were found, e.g. "block Lanczos, block 4, basis 120; CHOLMOD supernodal LLᵀ,
  /// AMD ordering": what the options chose, so that summary.json shows each option's effect.
  std::string method;

  // Set by a backend that solved a distributed problem (see SolverBackend::owned_rows), where
  // this process's K and M hold only its own rows and `vectors` is filled on the first process
  // only (zero rows elsewhere): what the framework cannot compute from a partial K.
  std::vector<double> residuals;  ///< per mode, ‖Kx − λMx‖₂ / (‖K‖₁ ‖x‖₂); empty: computed
  std::optional<double> k_one_norm;  ///< ‖K‖₁ of the whole K
  std::optional<double> m_one_norm;  ///< ‖M‖₁ of the whole M
  bool write_outputs = true;         ///< false on every process but the one that writes results
};

/// A solver backend; created per run by the registry from its options.
class SolverBackend {
 public:
  virtual ~SolverBackend() = default;
  virtual SolverResult solve(const GeneralizedProblem& problem, const SolverRequest& request) = 0;

  /// A backend that distributes the problem over processes returns the rows [first, last) of K
  /// and M that this process should assemble; it is asked once the unknowns are numbered, before
  /// assembly. nullopt (the default): this process assembles and solves everything.
  virtual std::optional<std::pair<long long, long long>> owned_rows(long long unknowns) {
    (void)unknowns;
    return std::nullopt;
  }

  /// The memory the solve will need beyond the assembled K and M (a factorization, a Krylov
  /// basis), asked before assembly so that a problem too large for the machine is refused with
  /// an estimate instead of running out of memory. nullopt (the default): no estimate.
  virtual std::optional<MemoryEstimate> estimate_memory(const ProblemSize& size,
                                                        const SolverRequest& request) const {
    (void)size, (void)request;
    return std::nullopt;
  }

  /// Why this backend will refuse a problem of `unknowns` unknowns (a size limit of its options),
  /// for the user; nullopt (the default): no limit. Asked once the model is built, by `chladni
  /// check` as by every run, so that a check never says OK to what the solve refuses.
  virtual std::optional<std::string> refusal(long long unknowns,
                                             const SolverRequest& request) const {
    (void)unknowns, (void)request;
    return std::nullopt;
  }

  /// Whether solve() honours SolverRequest::interval (a band [λ₁, λ₂) without the eigenvalues
  /// below it); false (the default): a band with a lower end is refused before the solve.
  virtual bool solves_intervals() const { return false; }

  /// The inertia of K − σM, counted independently of the eigensolver (an LDLᵀ factorization).
  /// nullopt (the default): this backend cannot count, and its results are reported as not
  /// verified. A distributed backend counts over the whole pencil.
  virtual std::optional<InertiaCount> count_below(const GeneralizedProblem& problem,
                                                  const SolverRequest& request, double sigma) {
    (void)problem, (void)request, (void)sigma;
    return std::nullopt;
  }
};

/// Creates a start vector of length n as the request describes (deterministic for a seed). With
/// a start_basis of n rows, it is the sum of the basis vectors (each scaled to unit length) plus
/// the seeded random vector scaled to the same length: the random half keeps every eigenvector
/// present, so a mode that the basis lacks (one entering from above) is still found.
Eigen::VectorXd make_start_vector(Eigen::Index n, const SolverRequest& request);

/// A shift strictly below the spectrum of a positive semi-definite pencil, so that K - σM is
/// positive definite even when K is singular (a free sheet): σ = -1e-7 · median(K_ii / M_ii).
double automatic_shift(const GeneralizedProblem& problem);

}  // namespace chladni
