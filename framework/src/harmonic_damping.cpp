#include "chladni/harmonic_damping.hpp"

#include <algorithm>
#include <cmath>

namespace chladni {

double HarmonicDamping::modal_coefficient(double lambda) const {
  if (spec_.rayleigh) return spec_.rayleigh->first + spec_.rayleigh->second * lambda;
  return 2 * spec_.zeta * std::sqrt(std::max(lambda, 0.0));
}

std::pair<std::complex<double>, std::complex<double>> HarmonicDamping::direct_factors(
    double omega) const {
  using C = std::complex<double>;
  if (spec_.rayleigh)
    return {C(1, omega * spec_.rayleigh->second), C(-omega * omega, omega * spec_.rayleigh->first)};
  return {C(1, 2 * spec_.zeta), C(-omega * omega, 0)};
}

}  // namespace chladni
