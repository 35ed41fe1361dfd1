#include "backend_cholmod_lanczos/spectra/spectra_lanczos.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "chladni/stopwatch.hpp"

namespace chladni::cholmod_lanczos {
namespace {

using Clock = SteadyClock;
using Lanczos = Spectra::SymGEigsShiftSolver<CholeskyShiftInvert, Spectra::SparseSymMatProd<double>,
                                             Spectra::GEigsMode::ShiftInvert>;

/// Spectra needs nev < ncv <= n; 0 asks for max(2·nev + 1, 20), which converges in few
/// restarts without making the Krylov basis (ncv vectors of length n) a memory problem.
Eigen::Index choose_ncv(long long requested, Eigen::Index nev, Eigen::Index n) {
  const Eigen::Index ncv = requested > 0 ? static_cast<Eigen::Index>(requested)
                                         : std::max<Eigen::Index>(2 * nev + 1, 20);
  return std::clamp(ncv, nev + 1, n);
}

void collect(const Lanczos& eigs, const CholeskyShiftInvert& op, SolverResult& r) {
  // Spectra counts the Lanczos factorizations, the first one and one after each restart.
  r.iterations = std::max(0, static_cast<int>(eigs.num_iterations()) - 1);
  r.operations = static_cast<long long>(eigs.num_operations());
  if (eigs.info() == Spectra::CompInfo::Successful ||
      eigs.info() == Spectra::CompInfo::NotConverging) {
    r.eigenvalues = eigs.eigenvalues();  // only the converged ones, ascending
    r.vectors = eigs.eigenvectors();     // M-normalised: Spectra works in the M inner product
  }
  r.converged = static_cast<int>(r.eigenvalues.size());
  if (eigs.info() == Spectra::CompInfo::Successful) {
    r.status = SolveStatus::Converged;
  } else {
    r.status = SolveStatus::NotConverged;
    r.message = fmt::format(
        "Lanczos did not converge within {} restarts: {} modes converged; raise "
        "solver.max_iterations or solver.options.ncv, or loosen solver.tolerance",
        r.iterations, r.converged);
  }
  if (op.description().find("LDL") != std::string::npos)
    r.message += (r.message.empty() ? "" : "; ") + op.description();
}

SolverResult solve_as_given(const GeneralizedProblem& problem, const SolverRequest& request,
                            const SpectraSolveOptions& opt) {
  const Eigen::Index n = problem.unknowns();
  const Eigen::Index nev = request.modes;
  const double sigma = request.shift ? *request.shift : automatic_shift(problem);
  SolverResult r;
  r.shift = sigma;

  CholeskyShiftInvert op(problem.K, problem.M, opt.factor, opt.cache, request.threads);
  const auto factor_start = Clock::now();
  // Spectra's constructor calls it again; the operator factors only once
  op.set_shift(sigma, request.progress);
  r.factorization_seconds = seconds_since(factor_start);
  if (!op.ok()) return SolverResult::failure(op.error(), sigma);
  if (op.reused_analysis()) r.reused = "symbolic factorization";

  Spectra::SparseSymMatProd<double> mass(problem.M);
  // A basis too small for the modes is refused, as the block method refuses it, rather than
  // silently raised; a recovery solve, which asks for more modes than the user did, may raise it.
  if (opt.ncv > 0 && opt.ncv <= nev && request.recovery == 0 && nev + 1 <= n)
    return SolverResult::failure(
        fmt::format("solver.options.ncv = {} is too small for the single-vector method: "
                    "{} modes (the wanted ones and two to check the last cluster) "
                    "need ncv of at least {}",
                    opt.ncv, nev, nev + 1),
        sigma);
  const Eigen::Index ncv = choose_ncv(opt.ncv, nev, n);
  r.method = fmt::format("Spectra Lanczos, ncv {}; {}", ncv, op.description());
  Lanczos eigs(op, mass, nev, ncv, sigma);
  const auto iteration_start = Clock::now();
  const Eigen::VectorXd start = make_start_vector(n, request);
  eigs.init(start.data());
  // Shift-invert maps the eigenvalues nearest σ to the largest 1/(λ - σ); SmallestAlge then
  // sorts the converged λ ascending.
  eigs.compute(Spectra::SortRule::LargestMagn, request.max_iterations, request.tolerance,
               Spectra::SortRule::SmallestAlge);
  r.iteration_seconds = seconds_since(iteration_start);
  collect(eigs, op, r);
  return r;
}

/// A power of four near M's largest diagonal entry (1 for a mass of order 1). Spectra's Lanczos
/// zeroes a residual whose largest entry is below machine epsilon (Arnoldi::init), an absolute
/// test on vectors normalised in the M inner product: with M's entries at 1e35 those are of
/// size 1e-17, the test fires, and wrong Ritz pairs come back as converged (λ₁ = 0.211 for
/// 0.162 on a 10×10 sheet with Fs = m = 1e35). K/s and M/s with s a power of four have the same
/// eigenvalues, are exact, and turn the vectors back with an exact factor √s.
double mass_scale(const SparseMatrix& M) {
  const double largest = M.diagonal().cwiseAbs().maxCoeff();
  if (!(largest > 0) || !std::isfinite(largest)) return 1;
  return std::exp2(2 * std::round(std::log2(largest) / 2));
}

}  // namespace

SolverResult solve_spectra_lanczos(const GeneralizedProblem& problem, const SolverRequest& request,
                                   const SpectraSolveOptions& options) {
  const double s = mass_scale(problem.M);
  if (s == 1) return solve_as_given(problem, request, options);
  GeneralizedProblem scaled;
  scaled.K = problem.K / s;
  scaled.M = problem.M / s;
  SolverResult r = solve_as_given(scaled, request, options);
  r.vectors /= std::sqrt(s);  // xᵀ(M/s)x = 1 becomes xᵀMx = 1
  return r;
}

}  // namespace chladni::cholmod_lanczos
