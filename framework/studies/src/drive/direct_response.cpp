#include "chladni/direct_response.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace chladni {

DirectResponse::DirectResponse(const GeneralizedProblem& problem, HarmonicDamping damping)
    : damping_(damping) {
  // Explicit zeros put K and M on one pattern, so A = aK + bM is a sum of value arrays.
  const SparseMatrix k = problem.K + 0.0 * problem.M, m = 0.0 * problem.K + problem.M;
  k_ = k.cast<std::complex<double>>();
  m_ = m.cast<std::complex<double>>();
  k_.makeCompressed();
  m_.makeCompressed();
  a_ = k_;
  lu_.analyzePattern(a_);
}

void DirectResponse::factorize(double omega) {
  if (omega == factorized_at_) return;
  const auto [a, b] = damping_.factors(omega);
  for (Eigen::Index e = 0; e < a_.nonZeros(); ++e)
    a_.valuePtr()[e] = a * k_.valuePtr()[e] + b * m_.valuePtr()[e];
  lu_.factorize(a_);
  if (lu_.info() != Eigen::Success)
    throw std::runtime_error(fmt::format(
        "the direct solve is singular at ω = {:g} rad/s (an undamped resonance or a zero mode at "
        "ω = 0): {}",
        omega, lu_.lastErrorMessage()));
  factorized_at_ = omega;
}

Eigen::MatrixXcd DirectResponse::at(double omega, const Eigen::MatrixXd& forces) {
  factorize(omega);
  const Eigen::MatrixXcd rhs = forces.cast<std::complex<double>>();
  return lu_.solve(rhs);
}

}  // namespace chladni
