#include "chladni/completeness.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace chladni {
namespace {

/// How often σ is moved when it lands (numerically) on an eigenvalue.
constexpr int kShiftMoves = 4;

/// Computed zero eigenvalues are rounding errors of about ε times the typical Kᵢᵢ/Mᵢᵢ; this many
/// times that is still "zero" (a true eigenvalue below it cannot be told from zero by its value).
constexpr double kRoundingFactor = 1e3;

double hz(double lambda) { return std::sqrt(std::max(lambda, 0.0)) / (2 * std::numbers::pi); }

bool same_cluster(double a, double b, double rtol) {
  return std::fabs(b - a) <= rtol * std::max(std::fabs(a), std::fabs(b));
}

long long count_below(const Eigen::VectorXd& eigenvalues, double sigma) {
  return static_cast<long long>((eigenvalues.array() < sigma).count());
}

/// The inertia at σ, moving σ up by a small fraction of the gap when it lands on an eigenvalue.
std::optional<InertiaCount> count_inertia(SolverBackend& backend, const GeneralizedProblem& problem,
                                          const SolverRequest& request, double& sigma,
                                          double step) {
  std::optional<InertiaCount> count;
  const ProgressPhase phase(request.progress, "completeness");
  for (int move = 0; move <= kShiftMoves; ++move) {
    phase.status(fmt::format("counting the eigenvalues below σ = {:.6g} (LDLᵀ of K − σM)", sigma));
    count = backend.count_below(problem, request, sigma);
    if (!count || !count->singular) return count;
    sigma += step;
  }
  return count;
}

std::string missing_message(long long counted, long long found, double sigma) {
  if (counted > found)
    return fmt::format(
        "completeness check failed: K − σM has {} eigenvalues below σ = {:.6g} ({:.6g} Hz) but "
        "the solver found {}: {} mode{} below {:.6g} Hz may be missing; raise solver.modes or "
        "solver.max_iterations, or try solver.options.method: block",
        counted, sigma, hz(sigma), found, counted - found, counted - found == 1 ? "" : "s",
        hz(sigma));
  return fmt::format(
      "completeness check failed: K − σM has {} eigenvalues below σ = {:.6g} ({:.6g} Hz) but the "
      "solver returned {}: {} of them are spurious copies",
      counted, sigma, hz(sigma), found, found - counted);
}

/// The solve's own count (spectrum slicing), when it reaches above the wanted modes: then no
/// count of the check's own is needed.
bool take_own_count(const SolverResult& solved, int wanted, CompletenessReport& report) {
  if (!solved.own_count) return false;
  const SolverResult::OwnCount& own = *solved.own_count;
  const long long found = count_below(solved.eigenvalues, own.shift);
  if (found < wanted) return false;
  report.method = "inertia";
  report.shift = own.shift;
  report.counter = own.count.method;
  report.count_below_shift = own.count.below;
  report.reported_below_shift = solved.first_index + found;
  return true;
}

/// One count at the σ the eigenvalues call for; false when the backend cannot count.
bool check_once(const GeneralizedProblem& problem, const SolverRequest& request, int wanted,
                const SolverResult& solved, SolverBackend& backend, const CheckSettings& settings,
                CompletenessReport& report) {
  if (take_own_count(solved, wanted, report)) return true;
  const Eigen::VectorXd& lambda = solved.eigenvalues;
  const double level = zero_level(problem, solved);
  double sigma = completeness_shift(lambda, wanted, settings.cluster_tolerance, level);
  const double top = lambda[std::min<Eigen::Index>(wanted, lambda.size()) - 1];
  const double step = 1e-3 * std::max(sigma - top, 1e-12 * std::fabs(top) + 1e-300);
  const auto count = count_inertia(backend, problem, request, sigma, step);
  if (!count) return false;
  report.method = "inertia";
  report.shift = sigma;
  report.counter = count->method;
  report.seconds += count->seconds;
  report.count_below_shift = count->below;
  report.reported_below_shift = solved.first_index + count_below(lambda, sigma);
  if (count->singular)
    report.note = fmt::format(
        "no reliable count at σ = {:.6g}: it lies on an eigenvalue however it is moved, or the "
        "factorization failed ({})",
        sigma, count->method);
  return true;
}

}  // namespace

double completeness_shift(const Eigen::VectorXd& eigenvalues, int wanted, double cluster_tolerance,
                          double zero_level) {
  const Eigen::Index n = eigenvalues.size();
  auto together = [&](double a, double b) {
    return same_cluster(a, b, cluster_tolerance) ||
           (std::fabs(a) <= zero_level && std::fabs(b) <= zero_level);
  };
  Eigen::Index last = std::min<Eigen::Index>(wanted, n) - 1;
  while (last + 1 < n && together(eigenvalues[last], eigenvalues[last + 1])) ++last;
  const double top =
      std::max(eigenvalues[last],
               std::fabs(eigenvalues[last]) <= zero_level ? zero_level : eigenvalues[last]);
  if (last + 1 < n) return top + 0.5 * (eigenvalues[last + 1] - top);
  // The cluster runs to the last computed mode: just above it, so that any member the solve has
  // not reached is counted (and found by the recovery).
  return top + std::max(1e-6 * std::fabs(top), std::numeric_limits<double>::min());
}

SolverResult solve_verified(const GeneralizedProblem& problem, SolverRequest request, int wanted,
                            SolverBackend& backend, const CheckSettings& settings,
                            CompletenessReport& report) {
  const Eigen::Index n = problem.unknowns();
  SolverResult solved = backend.solve(problem, request);
  for (int attempt = 0;; ++attempt) {
    report.solves = attempt + 1;
    report.note.clear();
    if (solved.status != SolveStatus::Converged || solved.eigenvalues.size() < wanted) {
      report.note = "the solve did not converge";
      return solved;
    }
    if (!check_once(problem, request, wanted, solved, backend, settings, report)) {
      report.note = "the backend cannot count eigenvalues (no inertia)";
      return solved;
    }
    if (!report.note.empty()) return solved;  // σ on an eigenvalue: the count says nothing
    if (report.count_below_shift == report.reported_below_shift) {
      report.status = "verified";
      if (attempt > 0)
        report.note =
            fmt::format("verified after {} recovery solve{}", attempt, attempt == 1 ? "" : "s");
      return solved;
    }
    if (attempt == settings.max_recoveries) break;
    // Ask again for every counted eigenvalue and two more, from another start, more thoroughly.
    request.recovery = attempt + 1;
    request.modes = static_cast<int>(std::min<long long>(
        n, std::max<long long>(request.modes, report.count_below_shift + 2) + 2 * attempt));
    request.seed += 0x9e3779b97f4a7c15ULL;
    solved = backend.solve(problem, request);
  }
  report.status = "failed";
  solved.status = SolveStatus::NotConverged;
  const std::string why =
      missing_message(report.count_below_shift, report.reported_below_shift, report.shift);
  solved.message = solved.message.empty() ? why : why + "; " + solved.message;
  return solved;
}

ZeroModes decide_zero_modes(const GeneralizedProblem& problem, const Eigen::VectorXd& lambda,
                            double k_norm, double level, SolverBackend* backend,
                            const SolverRequest& request, const CheckSettings& settings) {
  ZeroModes out;
  const Eigen::Index n = lambda.size();
  if (n == 0) return out;
  if (k_norm == 0) {  // no stiffness at all: every mode is a zero mode
    out.count = static_cast<int>(n);
    return out;
  }
  Eigen::Index run = 0;
  while (run < n && std::fabs(lambda[run]) <= level) ++run;
  // The largest z whose modes are far below the next one: a real gap, not a soft spring.
  Eigen::Index z = run == n ? n : std::min(run, n - 1);
  if (z < n)
    for (; z > 0; --z) {
      const double largest = lambda.head(z).cwiseAbs().maxCoeff();
      if (lambda[z] > 0 && largest <= settings.zero_tolerance * lambda[z]) break;
    }
  out.count = static_cast<int>(z);
  if (z == 0 || !backend) return out;
  // Every computed mode is within rounding of zero: count at the rounding level itself.
  out.shift = z == n ? level : std::sqrt(settings.zero_tolerance) * lambda[z];
  const auto count = backend->count_below(problem, request, out.shift);
  if (!count || count->singular) return out;
  out.by_inertia = true;
  // K − τM has as many negative pivots as K has null vectors (τ below every nonzero eigenvalue).
  out.count = static_cast<int>(std::min<long long>(z, count->below));
  return out;
}

double zero_level(const GeneralizedProblem& problem, const SolverResult& solved) {
  const double eps = std::numeric_limits<double>::epsilon();
  // A distributed solve leaves this process only its own rows, and every process must decide
  // alike (the inertia count is collective): the whole pencil's norms stand in there.
  if (solved.k_one_norm && solved.m_one_norm && *solved.m_one_norm > 0)
    return kRoundingFactor * eps * *solved.k_one_norm / *solved.m_one_norm;
  // The typical ratio, not ‖K‖/min M: one 1e15 spring must not make λ = 0.0075 look like zero.
  return kRoundingFactor * eps * 1e7 * -automatic_shift(problem);
}

}  // namespace chladni
