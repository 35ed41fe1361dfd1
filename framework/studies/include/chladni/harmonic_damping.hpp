#pragma once
// Damping of a harmonic response. Both methods solve one equation, (a·K + b·M) x = f:
//   structural damping with loss factor 2ζ (the default): a = 1 + 2iζ,  b = −ω²,
//   Rayleigh damping C = αM + βK:                        a = 1 + iωβ,  b = −ω² + iωα.
// In the modal basis mode k's equation is (a·λ_k + b) q_k = φ_kᵀf, so superposition over all
// modes is the direct solve exactly. docs/driven-response.md explains the choice.
#include <complex>
#include <utility>

#include "chladni/drive_spec.hpp"

namespace chladni {

class HarmonicDamping {
 public:
  explicit HarmonicDamping(DampingSpec spec) : spec_(spec) {}

  /// (a, b) of the dynamic matrix a·K + b·M at ω.
  std::pair<std::complex<double>, std::complex<double>> factors(double omega) const;

  /// Mode k's dynamic stiffness a·λ_k + b at ω.
  std::complex<double> modal_denominator(double lambda, double omega) const;

  bool rayleigh() const { return spec_.rayleigh.has_value(); }
  const DampingSpec& spec() const { return spec_; }

 private:
  DampingSpec spec_;
};

}  // namespace chladni
