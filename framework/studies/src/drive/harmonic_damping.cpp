#include "chladni/harmonic_damping.hpp"

namespace chladni {

std::pair<std::complex<double>, std::complex<double>> HarmonicDamping::factors(double omega) const {
  using C = std::complex<double>;
  if (spec_.rayleigh)
    return {C(1, omega * spec_.rayleigh->second), C(-omega * omega, omega * spec_.rayleigh->first)};
  return {C(1, 2 * spec_.zeta), C(-omega * omega, 0)};
}

std::complex<double> HarmonicDamping::modal_denominator(double lambda, double omega) const {
  const auto [a, b] = factors(omega);
  return a * lambda + b;
}

}  // namespace chladni
