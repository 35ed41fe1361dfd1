#pragma once
// The modal method: superposition over the computed modes with a static correction for the modes
// left out,
//   x(ω) = Σ_k φ_k φ_kᵀf / (λ_k − ω² + iωc_k) + [(K − σM)⁻¹ − Σ_k φ_kφ_kᵀ/(λ_k − σ)] f.
// σ = 0 when K is regular; with zero modes (K singular) σ is a small negative shift, so the
// correction stays defined (the zero modes are among the computed ones).
#include <Eigen/Dense>

#include "chladni/generalized_problem.hpp"
#include "chladni/harmonic_damping.hpp"
#include "chladni/modal_analysis.hpp"

namespace chladni {

class ModalResponse {
 public:
  /// `modal` must outlive this object; `force` is the load vector on the unknowns.
  ModalResponse(const GeneralizedProblem& problem, const ModalResult& modal,
                HarmonicDamping damping, const Eigen::VectorXd& force);

  Eigen::VectorXcd at(double omega) const;

  /// Bound on ‖x_exact − x_modal‖_M (x_exact with the same damping): the modes left out have
  /// λ ≥ λ_N, where the static correction's error per unit of their load is largest, so
  ///   ‖e‖_M ≤ ‖f_left‖_{M⁻¹} (ω² + |σ| + ωc(λ_N)) / ((λ_N − σ)(λ_N − ω²)),
  /// with ‖f_left‖²_{M⁻¹} = fᵀM⁻¹f − Σ(φ_kᵀf)². Infinite when ω² ≥ λ_N.
  double truncation_bound(double omega) const;

  double shift() const { return sigma_; }

 private:
  const ModalResult& modal_;
  HarmonicDamping damping_;
  Eigen::VectorXd load_;        // φ_kᵀ f
  Eigen::VectorXd correction_;  // the static correction
  double sigma_ = 0;
  double left_norm_ = 0;  // ‖f_left‖_{M⁻¹}
};

}  // namespace chladni
