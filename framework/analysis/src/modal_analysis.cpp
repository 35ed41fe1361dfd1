#include "chladni/modal_analysis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "chladni/canonical_basis.hpp"
#include "chladni/clusters.hpp"
#include "chladni/rayleigh.hpp"

namespace chladni {

double one_norm(const SparseMatrix& A) {
  double best = 0;
  for (int c = 0; c < A.outerSize(); ++c) {
    double sum = 0;
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) sum += std::fabs(it.value());
    best = std::max(best, sum);
  }
  return best;
}

namespace {

// The sign of an eigenvector is arbitrary; fix it so the entry of largest magnitude (the first
// such, on ties) is positive, which makes output reproducible across backends. Ties are judged to
// 1e-6: an antisymmetric mode has its largest entries in ± pairs that solver noise (~1e-12) would
// otherwise order at random.
void fix_sign(Eigen::Ref<Eigen::VectorXd> v) {
  if (v.size() == 0) return;  // a distributed solve's vectors live on the writing process only
  const double largest = v.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::fabs(v[i]) >= largest * (1 - 1e-6)) {
      if (v[i] < 0) v = -v;
      return;
    }
}

// A distributed solve leaves this process only its own rows of K and M (the others are empty),
// which cannot test a symmetry or weigh a rotation.
bool whole_pencil(const GeneralizedProblem& p) {
  return p.M.rows() > 0 && (p.M.diagonal().array() > 0).all();
}

// Rotates every cluster to the canonical basis when asked and possible; records what was done.
std::vector<std::string> choose_basis(const GeneralizedProblem& problem, SolverResult& solved,
                                      const std::vector<int>& clusters, const SolverSpec& spec,
                                      const std::vector<DofMirror>& mirrors, ModalResult& out) {
  std::vector<std::string> signatures(static_cast<std::size_t>(solved.eigenvalues.size()));
  if (spec.basis != "canonical") return signatures;
  if (solved.vectors.rows() == 0 || !whole_pencil(problem)) {
    out.basis_note = "distributed solve: the canonical rotation needs the whole pencil";
    return signatures;
  }
  const CanonicalBasis basis(problem, mirrors);
  signatures = basis.apply(solved.vectors, clusters);
  out.basis = "canonical";
  out.symmetries = basis.symmetry_names();
  return signatures;
}

/// The Kato–Temple bound of mode i plus the floor (RayleighQuotient::bound), with δ the distance
/// from its Rayleigh quotient to the nearest computed mode of another cluster less that mode's
/// own first-order bound (so δ is a lower bound on the gap to every other eigenvalue); and the
/// Davis–Kahan angle bound ρ/δ.
void error_bounds(const std::vector<RayleighQuotient>& q, const std::vector<int>& clusters,
                  std::size_t i, ModeInfo& m) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < q.size(); ++j)
    if (clusters[j] != clusters[i])
      gap = std::min(gap, std::fabs(q[j].lambda - q[i].lambda) - q[j].loose_bound());
  m.eigenvalue_error_bound = q[i].bound(gap);
  const double rho = q[i].residual;
  m.angle_bound = std::isfinite(gap) && gap > rho ? std::min(1.0, rho / gap) : 1.0;
}

/// The bound of a member of a cluster of several modes. Kato–Temple needs one eigenvalue in its
/// interval, which a cluster does not give; and the canonical basis, not the value, orders the
/// modes within it, so a spring that splits a pair by less than the cluster tolerance leaves
/// each member's quotient between the two eigenvalues. With H = XᵀKX over the cluster's
/// M-orthonormal vectors, its off-diagonal entries are at most the residuals ρⱼ, its eigenvalues
/// lie within the block residual ‖R‖ ≤ √Σρⱼ² of the cluster's eigenvalues (sorted), and its
/// diagonal (the quotients) within its eigenvalues' spread, itself at most the quotients'
/// spread plus 2·max ρⱼ: bound = spread + 3·√Σρⱼ² + the floor.
double cluster_bound(const std::vector<RayleighQuotient>& q, const std::vector<int>& clusters,
                     std::size_t i) {
  double lo = q[i].lambda, hi = q[i].lambda, squares = 0;
  for (std::size_t j = 0; j < q.size(); ++j)
    if (clusters[j] == clusters[i]) {
      lo = std::min(lo, q[j].lambda), hi = std::max(hi, q[j].lambda);
      // The residual of the part the vector lives on where that is the smaller (rayleigh.hpp).
      const double rho = std::min(q[j].residual, q[j].part_offset + q[j].part_residual);
      squares += rho * rho;
    }
  return (hi - lo) + 3 * std::sqrt(squares) + std::max(q[i].rounding, q[i].part_rounding);
}

/// A negative eigenvalue whose error interval does not reach zero is no rounding: K is not
/// positive semi-definite, or the solve went wrong. It is never written as a vibration.
void refuse_negative(ModalResult& out) {
  for (std::size_t i = 0; i < out.modes.size(); ++i) {
    const ModeInfo& m = out.modes[i];
    if (m.zero_mode || !(m.eigenvalue < 0)) continue;
    out.solver.status = SolveStatus::NotConverged;
    const std::string note = fmt::format(
        "mode {} has the eigenvalue {:.6g}, below zero by more than its error bound {:.3g}: "
        "either K is not positive semi-definite (a component with negative stiffness) or the "
        "solve failed; no frequency is reported for it",
        i + 1, m.eigenvalue, m.eigenvalue_error_bound);
    out.solver.message = out.solver.message.empty() ? note : note + "; " + out.solver.message;
    return;
  }
}

double residual(const GeneralizedProblem& p, const Eigen::VectorXd& x, double lambda,
                double knorm) {
  const Eigen::VectorXd r = p.K * x - lambda * (p.M * x);
  const double denom = knorm * x.norm();
  return denom > 0 ? r.norm() / denom : r.norm();
}

// A backend's "converged" is checked against chladni's own residuals: Spectra once reported
// wrong Ritz pairs as converged (residual 0.16, exit 0) on a pencil it mis-scaled. A residual
// 1e4 times the tolerance, and at least 1e-6, is no rounding: the result is marked not
// converged (exit 3, written with that status) instead of passing as a trusted answer.
/// The relative spread max|λ − λ'|/max|λ| of the cluster holding mode i.
double cluster_spread(const std::vector<double>& lambda, const std::vector<int>& clusters,
                      std::size_t i) {
  double lo = lambda[i], hi = lambda[i];
  for (std::size_t j = 0; j < lambda.size(); ++j)
    if (clusters[j] == clusters[i]) lo = std::min(lo, lambda[j]), hi = std::max(hi, lambda[j]);
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  return scale > 0 ? (hi - lo) / scale : 0.0;
}

/// Who made mode i's residual large: chladni's rotation within a cluster of several modes, or
/// the backend.
std::string residual_culprit(const ModalResult& out, const std::vector<double>& solved_lambda,
                             const std::vector<int>& clusters, std::size_t i) {
  if (out.basis != "canonical" || out.modes[i].multiplicity < 2)
    return "the backend reported convergence, but";
  return fmt::format(
      "chladni's canonical rotation within cluster {} (solver.cluster_tolerance grouped {} "
      "eigenvalues that differ by {:.3g} relative, so they are not one eigenvalue) spoiled it: "
      "lower solver.cluster_tolerance or set solver.basis: solver;",
      out.modes[i].cluster, out.modes[i].multiplicity, cluster_spread(solved_lambda, clusters, i));
}

void distrust_large_residuals(ModalResult& out, double tolerance,
                              const std::vector<double>& solved_lambda,
                              const std::vector<int>& clusters) {
  if (out.solver.status != SolveStatus::Converged) return;
  const double limit = std::max(1e-6, 1e4 * tolerance);
  for (std::size_t i = 0; i < out.modes.size(); ++i) {
    if (!(out.modes[i].residual > limit)) continue;
    out.solver.status = SolveStatus::NotConverged;
    const std::string note = fmt::format(
        "{} mode {} has the residual ‖Kx − λMx‖/(‖K‖₁‖x‖) = {:.3g}, above {:.3g}; its eigenpair "
        "cannot be trusted",
        residual_culprit(out, solved_lambda, clusters, i), i + 1, out.modes[i].residual, limit);
    out.solver.message = out.solver.message.empty() ? note : note + "; " + out.solver.message;
    return;
  }
}

}  // namespace

ModalResult analyse_modes(const GeneralizedProblem& problem, SolverResult solved,
                          const SolverSpec& spec, int wanted, const ZeroModes& zeros,
                          const std::vector<DofMirror>& mirrors) {
  ModalResult out;
  // A distributed backend knows the norms of the whole pencil; this process holds only its rows.
  out.k_norm = solved.k_one_norm.value_or(one_norm(problem.K));
  const bool whole = whole_solution(problem, solved);
  const int got = static_cast<int>(solved.eigenvalues.size());
  std::vector<double> lambda(got);
  std::vector<bool> zero(got);
  for (int i = 0; i < got; ++i) {
    lambda[i] = solved.eigenvalues[i];
    zero[i] = i < zeros.count;
  }
  out.zero_decision = zeros;
  const std::vector<double> solved_lambda = lambda;
  const auto clusters = cluster_ids(lambda, zero, spec.cluster_tolerance);
  const auto mult = multiplicities(clusters);
  const auto signatures = choose_basis(problem, solved, clusters, spec, mirrors, out);
  // After the rotation, each reported eigenvalue is the Rayleigh quotient of the vector written.
  std::vector<RayleighQuotient> q;
  if (whole) {
    const RayleighEvaluator rayleigh(problem);
    for (int i = 0; i < got; ++i) q.push_back(rayleigh(solved.vectors.col(i)));
  }
  // A cluster of repeated eigenvalues cut by the count asked for is reported whole from the
  // extra modes computed beyond `wanted` (solve_system asks for two): a pair's partner is never
  // left out while its multiplicity says ×2. A cluster that reaches past every computed mode is
  // left at the count asked and flagged (cluster_cut, printed by the commands).
  const int asked = std::min(wanted, got);
  int end = asked;
  while (end > 0 && end < got && clusters[end] == clusters[end - 1]) ++end;
  const int shown = end < got ? end : asked;  // a cluster that reaches past them all stays cut
  out.vectors = solved.vectors.leftCols(shown);
  for (int i = 0; i < shown; ++i) {
    fix_sign(out.vectors.col(i));
    ModeInfo m;
    m.zero_mode = zero[i];
    const auto at = static_cast<std::size_t>(i);
    if (whole) {
      lambda[at] = q[at].lambda;
      m.residual = out.k_norm > 0 ? q[at].residual_2 / out.k_norm : q[at].residual_2;
      error_bounds(q, clusters, at, m);
      if (mult[at] > 1) m.eigenvalue_error_bound = cluster_bound(q, clusters, at);
    } else {
      m.residual = !solved.residuals.empty()
                       ? solved.residuals.at(at)
                       : residual(problem, out.vectors.col(i), lambda[at], out.k_norm);
    }
    m.eigenvalue = m.zero_mode ? 0.0 : lambda[at];
    m.omega = std::sqrt(std::max(m.eigenvalue, 0.0));
    m.frequency_hz = m.omega / (2 * std::numbers::pi);
    m.cluster = clusters[at];
    m.multiplicity = mult[at];
    m.symmetry = signatures[at];
    out.zero_modes += m.zero_mode ? 1 : 0;
    out.modes.push_back(m);
  }
  // If every computed mode after the last shown one is in the same cluster, that cluster may
  // continue beyond what was computed, so its multiplicity is a lower bound.
  out.cluster_cut = asked > 0 && got > asked && clusters[got - 1] == clusters[asked - 1];
  solved.vectors.resize(0, 0);
  out.solver = std::move(solved);
  distrust_large_residuals(out, spec.request.tolerance, solved_lambda, clusters);
  refuse_negative(out);
  return out;
}

}  // namespace chladni
