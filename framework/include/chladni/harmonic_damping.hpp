#pragma once
// Damping of a harmonic response (K − ω²M + iωC) x = f: a modal damping ratio ζ, or Rayleigh
// damping C = αM + βK. docs/driven-response.md explains the choice.
#include <complex>
#include <utility>

#include "chladni/drive_spec.hpp"

namespace chladni {

class HarmonicDamping {
 public:
  explicit HarmonicDamping(DampingSpec spec) : spec_(spec) {}

  /// c_k in mode k's equation q̈ + c_k q̇ + λ_k q = φ_kᵀf: 2ζω_k, or α + βλ_k.
  double modal_coefficient(double lambda) const;

  /// The dynamic matrix of the direct method as a·K + b·M at ω. Rayleigh damping is exact; a
  /// modal ratio ζ becomes the structural damping 2iζK, which equals modal damping at every
  /// resonance (ω = ω_k) and is the usual way to give a sparse solve a ratio ζ.
  std::pair<std::complex<double>, std::complex<double>> direct_factors(double omega) const;

  bool rayleigh() const { return spec_.rayleigh.has_value(); }
  const DampingSpec& spec() const { return spec_; }

 private:
  DampingSpec spec_;
};

}  // namespace chladni
