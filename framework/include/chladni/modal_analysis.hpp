#pragma once
// Backend-independent post-processing of a solve: the canonical basis of each cluster of repeated
// eigenvalues (canonical_basis.hpp), deterministic signs, residuals, zero modes and clusters.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "chladni/completeness.hpp"
#include "chladni/generalized_problem.hpp"
#include "chladni/scenario.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

struct ModeInfo {
  double eigenvalue = 0;    ///< λ = ω² (0 for a zero mode)
  double omega = 0;         ///< rad/s
  double frequency_hz = 0;  ///< ω / 2π
  int cluster = 0;
  int multiplicity = 1;
  double residual = 0;      ///< ‖Kx − λMx‖₂ / (‖K‖₁ ‖x‖₂)
  /// With ρ = ‖Kx − λMx‖_{M⁻¹} / ‖x‖_M and the gap to the nearest computed eigenvalue of another
  /// cluster: |λ − λ_true| ≤ min(ρ, ρ²/gap) (Kato–Temple), and the sine of the angle between x
  /// and its cluster's eigenspace ≤ ρ/gap (Davis–Kahan). Negative: not computed (a distributed
  /// solve's rows).
  double eigenvalue_error_bound = -1;
  double angle_bound = -1;
  bool zero_mode = false;
  std::string symmetry;  ///< e.g. "x+ y-" under the pencil's mirrors (canonical basis only)
};

struct ModalResult {
  std::vector<ModeInfo> modes;
  Eigen::MatrixXd vectors;  ///< unknowns × modes, M-orthonormal, largest entry positive
  SolverResult solver;      ///< status, iterations, timings (vectors moved out)
  double k_norm = 0;        ///< ‖K‖₁
  int zero_modes = 0;
  bool cluster_cut = false;  ///< the last reported cluster may continue past the computed modes
  std::string basis = "solver";         ///< "canonical" or "solver": the basis within clusters
  std::string basis_note;               ///< why the canonical basis was not applied, if asked
  std::vector<std::string> symmetries;  ///< mirrors of the pencil the canonical basis used
  CompletenessReport completeness;      ///< the proof that no mode is missing (or why none)
  ZeroModes zero_decision;              ///< how the zero modes were decided
};

/// `wanted` modes are reported; any extra modes the solver returned only serve to tell whether
/// the last cluster is complete. A result the backend called converged is marked not converged
/// when a reported mode's residual exceeds max(1e-6, 1e4·tolerance). `zeros` says how many of the
/// lowest modes are zero modes (decide_zero_modes).
ModalResult analyse_modes(const GeneralizedProblem& problem, SolverResult solved,
                          const SolverSpec& spec, int wanted, const ZeroModes& zeros);

/// ‖K‖₁: the largest column sum of |K|.
double one_norm(const SparseMatrix& A);

}  // namespace chladni
