#include "chladni/modal_analysis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "chladni/canonical_basis.hpp"
#include "chladni/clusters.hpp"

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
                                      ModalResult& out) {
  std::vector<std::string> signatures(static_cast<std::size_t>(solved.eigenvalues.size()));
  if (spec.basis != "canonical") return signatures;
  if (solved.vectors.rows() == 0 || !whole_pencil(problem)) {
    out.basis_note = "distributed solve: the canonical rotation needs the whole pencil";
    return signatures;
  }
  const CanonicalBasis basis(problem);
  signatures = basis.apply(solved.vectors, clusters);
  out.basis = "canonical";
  out.symmetries = basis.symmetry_names();
  return signatures;
}

// |x|ᵀ|K||x|, summed over K's entries rather than with a copy of |K| (60 MB at 1000²).
double engaged_stiffness(const SparseMatrix& K, const Eigen::Ref<const Eigen::VectorXd>& x) {
  double sum = 0;
  for (Eigen::Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it)
      sum += std::fabs(it.value() * x[it.row()] * x[j]);
  return sum;
}

// The level below which each computed λ counts as zero: zero_tolerance times the stiffness the
// mode engages, |x|ᵀ|K||x| / xᵀMx. Rounding in λ = xᵀKx / xᵀMx is bounded by a few ε times
// that, and a rigid mode (Kx = 0) still engages the springs it carries along unstretched, so
// its λ of rounding size stays below the level. ‖K‖₁/‖M‖₁ bounds the level and serves where
// the vectors or the whole pencil are missing (a distributed solve). With ‖K‖₁ alone, one stiff
// spring (an anchor of 1e12 N/m on a sheet of Fs = 1) made every mode that does not move it a
// "zero mode", reported as λ = 0.
std::vector<double> zero_levels(const GeneralizedProblem& p, const SolverResult& solved,
                                double tolerance, double global_scale) {
  const auto count = static_cast<std::size_t>(solved.eigenvalues.size());
  std::vector<double> level(count, tolerance * global_scale);
  if (solved.vectors.cols() < solved.eigenvalues.size() || solved.vectors.rows() == 0 ||
      !whole_pencil(p))
    return level;
  for (std::size_t i = 0; i < count; ++i) {
    const auto x = solved.vectors.col(static_cast<Eigen::Index>(i));
    const double mass = x.dot(p.M * x);
    if (mass > 0) level[i] = std::min(level[i], tolerance * engaged_stiffness(p.K, x) / mass);
  }
  return level;
}

double residual(const GeneralizedProblem& p, const Eigen::VectorXd& x, double lambda, double knorm) {
  const Eigen::VectorXd r = p.K * x - lambda * (p.M * x);
  const double denom = knorm * x.norm();
  return denom > 0 ? r.norm() / denom : r.norm();
}

// A backend's "converged" is checked against chladni's own residuals: Spectra once reported
// wrong Ritz pairs as converged (residual 0.16, exit 0) on a pencil it mis-scaled. A residual
// 1e4 times the tolerance, and at least 1e-6, is no rounding: the result is marked not
// converged (exit 3, written with that status) instead of passing as a trusted answer.
void distrust_large_residuals(ModalResult& out, double tolerance) {
  if (out.solver.status != SolveStatus::Converged) return;
  const double limit = std::max(1e-6, 1e4 * tolerance);
  for (std::size_t i = 0; i < out.modes.size(); ++i) {
    if (!(out.modes[i].residual > limit)) continue;
    out.solver.status = SolveStatus::NotConverged;
    const std::string note = fmt::format(
        "the backend reported convergence, but mode {} has the residual "
        "‖Kx − λMx‖/(‖K‖₁‖x‖) = {:.3g}, above {:.3g}; its eigenpair cannot be trusted",
        i + 1, out.modes[i].residual, limit);
    out.solver.message = out.solver.message.empty() ? note : note + "; " + out.solver.message;
    return;
  }
}

}  // namespace

ModalResult analyse_modes(const GeneralizedProblem& problem, SolverResult solved,
                          const SolverSpec& spec, int wanted) {
  ModalResult out;
  // A distributed backend knows the norms of the whole pencil; this process holds only its rows.
  out.k_norm = solved.k_one_norm.value_or(one_norm(problem.K));
  const double m_norm = solved.m_one_norm.value_or(one_norm(problem.M));
  const bool given_residuals = !solved.residuals.empty();
  const auto zero_level =
      zero_levels(problem, solved, spec.zero_tolerance, out.k_norm / (m_norm > 0 ? m_norm : 1.0));
  const int got = static_cast<int>(solved.eigenvalues.size());
  std::vector<double> lambda(got);
  std::vector<bool> zero(got);
  for (int i = 0; i < got; ++i) {
    lambda[i] = solved.eigenvalues[i];
    zero[i] = std::fabs(lambda[i]) <= zero_level[static_cast<std::size_t>(i)];
  }
  const auto clusters = cluster_ids(lambda, zero, spec.cluster_tolerance);
  const auto mult = multiplicities(clusters);
  const auto signatures = choose_basis(problem, solved, clusters, spec, out);
  // Rotated vectors are no longer the ones a backend measured its residuals on.
  const bool measured = given_residuals && out.basis != "canonical";
  const int shown = std::min(wanted, got);
  out.vectors = solved.vectors.leftCols(shown);
  for (int i = 0; i < shown; ++i) {
    fix_sign(out.vectors.col(i));
    ModeInfo m;
    m.zero_mode = zero[i];
    m.residual = measured ? solved.residuals.at(i)
                          : residual(problem, out.vectors.col(i), lambda[i], out.k_norm);
    m.eigenvalue = m.zero_mode ? 0.0 : lambda[i];
    m.omega = std::sqrt(std::max(m.eigenvalue, 0.0));
    m.frequency_hz = m.omega / (2 * std::numbers::pi);
    m.cluster = clusters[i];
    m.multiplicity = mult[i];
    m.symmetry = signatures[i];
    out.zero_modes += m.zero_mode ? 1 : 0;
    out.modes.push_back(m);
  }
  // If every computed mode after the last shown one is in the same cluster, that cluster may
  // continue beyond what was computed, so its multiplicity is a lower bound.
  out.cluster_cut = shown > 0 && got > shown && clusters[got - 1] == clusters[shown - 1];
  solved.vectors.resize(0, 0);
  out.solver = std::move(solved);
  distrust_large_residuals(out, spec.request.tolerance);
  return out;
}

}  // namespace chladni
