#pragma once
// The solver backend interface: a backend gets K and M and returns the lowest modes.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>

#include "chladni/generalized_problem.hpp"
#include "chladni/parameter.hpp"

namespace chladni {

struct SolverRequest {
  int modes = 20;                ///< number of lowest modes wanted
  std::optional<double> shift;   ///< σ for shift-invert; nullopt = chosen below the spectrum
  double tolerance = 1e-10;      ///< relative tolerance on the Ritz values
  int max_iterations = 1000;     ///< restarts (Krylov) or sweeps
  std::uint64_t seed = 1;        ///< seed of the start vector
  std::string start_vector = "random";  ///< "random" (seeded) or "ones" (MATLAB's default)
  double start_scale = 1.0;      ///< multiplies the start vector (the seed's Figure 16 experiment)
  ParamSet options;              ///< backend-specific options, validated against its schema
};

enum class SolveStatus { Converged, NotConverged, Failed };

struct SolverResult {
  Eigen::VectorXd eigenvalues;  ///< ascending λ = ω²
  Eigen::MatrixXd vectors;      ///< one column per mode, M-normalised
  int converged = 0;
  SolveStatus status = SolveStatus::Failed;
  std::string message;          ///< what happened, for the user, when not converged or failed
  int iterations = 0;           ///< restarts or sweeps
  long long operations = 0;     ///< operator applications (solves), when known
  double shift = 0;             ///< the shift actually used
  double factorization_seconds = 0;
  double iteration_seconds = 0;
};

/// A solver backend; created per run by the registry from its options.
class SolverBackend {
 public:
  virtual ~SolverBackend() = default;
  virtual SolverResult solve(const GeneralizedProblem& problem, const SolverRequest& request) = 0;
};

/// Creates a start vector of length n as the request describes (deterministic for a seed).
Eigen::VectorXd make_start_vector(Eigen::Index n, const SolverRequest& request);

/// A shift strictly below the spectrum of a positive semi-definite pencil, so that K - σM is
/// positive definite even when K is singular (a free sheet): σ = -1e-7 · mean(K_ii / M_ii).
double automatic_shift(const GeneralizedProblem& problem);

}  // namespace chladni
