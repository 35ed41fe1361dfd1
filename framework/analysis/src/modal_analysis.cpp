#include "chladni/modal_analysis.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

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

double residual(const GeneralizedProblem& p, const Eigen::VectorXd& x, double lambda,
                double knorm) {
  const Eigen::VectorXd r = p.K * x - lambda * (p.M * x);
  const double denom = knorm * x.norm();
  return denom > 0 ? r.norm() / denom : r.norm();
}

/// ‖y‖_{M⁻¹}: M is lumped (diagonal) for every built-in component; a plugin's consistent mass
/// is factored once.
class InverseMassNorm {
 public:
  explicit InverseMassNorm(const SparseMatrix& M) : diagonal_(M.nonZeros() == M.rows()) {
    if (diagonal_)
      inverse_ = M.diagonal().cwiseInverse();
    else
      llt_.compute(M);
  }
  double operator()(const Eigen::VectorXd& y) const {
    if (diagonal_) return std::sqrt((y.array().square() * inverse_.array()).sum());
    return std::sqrt(std::max(y.dot(llt_.solve(y)), 0.0));
  }

 private:
  bool diagonal_;
  Eigen::VectorXd inverse_;
  Eigen::SimplicialLLT<SparseMatrix> llt_;
};

/// The distance from mode i's eigenvalue to the nearest computed one of another cluster.
double cluster_gap(const std::vector<double>& lambda, const std::vector<int>& clusters,
                   std::size_t i) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < lambda.size(); ++j)
    if (clusters[j] != clusters[i]) gap = std::min(gap, std::fabs(lambda[j] - lambda[i]));
  return gap;
}

/// Kato–Temple and Davis–Kahan bounds for mode i (ModeInfo's fields).
void error_bounds(const GeneralizedProblem& p, const InverseMassNorm& inverse_mass,
                  const Eigen::VectorXd& x, double gap, ModeInfo& m) {
  const double x_m = std::sqrt(std::max(x.dot(p.M * x), 0.0));
  if (!(x_m > 0)) return;
  const Eigen::VectorXd r = p.K * x - m.eigenvalue * (p.M * x);
  const double rho = inverse_mass(r) / x_m;
  m.eigenvalue_error_bound = std::isfinite(gap) ? std::min(rho, rho * rho / gap) : rho;
  m.angle_bound = std::isfinite(gap) && gap > 0 ? std::min(1.0, rho / gap) : 1.0;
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
                          const SolverSpec& spec, int wanted, const ZeroModes& zeros,
                          const std::vector<DofMirror>& mirrors) {
  ModalResult out;
  // A distributed backend knows the norms of the whole pencil; this process holds only its rows.
  out.k_norm = solved.k_one_norm.value_or(one_norm(problem.K));
  const bool given_residuals = !solved.residuals.empty();
  const int got = static_cast<int>(solved.eigenvalues.size());
  std::vector<double> lambda(got);
  std::vector<bool> zero(got);
  for (int i = 0; i < got; ++i) {
    lambda[i] = solved.eigenvalues[i];
    zero[i] = i < zeros.count;
  }
  out.zero_decision = zeros;
  const auto clusters = cluster_ids(lambda, zero, spec.cluster_tolerance);
  const auto mult = multiplicities(clusters);
  const auto signatures = choose_basis(problem, solved, clusters, spec, mirrors, out);
  // Rotated vectors are no longer the ones a backend measured its residuals on.
  const bool measured = given_residuals && out.basis != "canonical";
  const bool bounds = whole_pencil(problem) && solved.vectors.rows() == problem.unknowns();
  std::optional<InverseMassNorm> inverse_mass;
  if (bounds) inverse_mass.emplace(problem.M);
  const int shown = std::min(wanted, got);
  out.vectors = solved.vectors.leftCols(shown);
  for (int i = 0; i < shown; ++i) {
    fix_sign(out.vectors.col(i));
    ModeInfo m;
    m.zero_mode = zero[i];
    m.residual = measured ? solved.residuals.at(i)
                          : residual(problem, out.vectors.col(i), lambda[i], out.k_norm);
    m.eigenvalue = m.zero_mode ? 0.0 : lambda[i];
    if (bounds)
      error_bounds(problem, *inverse_mass, out.vectors.col(i),
                   cluster_gap(lambda, clusters, static_cast<std::size_t>(i)), m);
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
