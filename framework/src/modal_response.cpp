#include "chladni/modal_response.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "chladni/solver_backend.hpp"

namespace chladni {
namespace {

// (K − σM)⁻¹ f by a sparse LDLᵀ; K − σM is positive definite for σ below the spectrum.
Eigen::VectorXd static_solve(const GeneralizedProblem& p, double sigma, const Eigen::VectorXd& f) {
  const SparseMatrix A = p.K - sigma * p.M;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(A);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("the static correction's factorization of K - σM failed");
  return ldlt.solve(f);
}

}  // namespace

ModalResponse::ModalResponse(const GeneralizedProblem& problem, const ModalResult& modal,
                             HarmonicDamping damping, const Eigen::VectorXd& force)
    : modal_(modal), damping_(damping) {
  sigma_ = modal.zero_modes > 0 ? automatic_shift(problem) : 0.0;
  load_ = modal.vectors.transpose() * force;
  correction_ = static_solve(problem, sigma_, force);
  for (Eigen::Index k = 0; k < load_.size(); ++k)
    correction_ -= modal.vectors.col(k) * (load_[k] / (modal.modes[k].eigenvalue - sigma_));
  const Eigen::VectorXd m = problem.M.diagonal();
  const double total = force.cwiseQuotient(m).dot(force);
  left_norm_ = std::sqrt(std::max(total - load_.squaredNorm(), 0.0));
}

Eigen::VectorXcd ModalResponse::at(double omega) const {
  Eigen::VectorXcd coefficient(load_.size());
  for (Eigen::Index k = 0; k < load_.size(); ++k) {
    const double lambda = modal_.modes[k].eigenvalue;
    const std::complex<double> d(lambda - omega * omega,
                                 omega * damping_.modal_coefficient(lambda));
    coefficient[k] = load_[k] / d;
  }
  return modal_.vectors * coefficient + correction_.cast<std::complex<double>>();
}

double ModalResponse::truncation_bound(double omega) const {
  if (modal_.modes.empty()) return std::numeric_limits<double>::infinity();
  const double lc = modal_.modes.back().eigenvalue, w2 = omega * omega;
  if (w2 >= lc) return std::numeric_limits<double>::infinity();
  const double num = w2 + std::fabs(sigma_) + omega * damping_.modal_coefficient(lc);
  return left_norm_ * num / ((lc - sigma_) * (lc - w2));
}

}  // namespace chladni
