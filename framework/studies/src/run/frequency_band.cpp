#include "chladni/frequency_band.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <numbers>

#include "chladni/rayleigh.hpp"
#include "chladni/resource_guard.hpp"

namespace chladni {
namespace {

InputError band_error(const SolverSpec& s, const std::string& text) {
  return InputError(s.max_frequency_mark, s.max_frequency_key, text);
}

// The inertia count below σ; a σ that is itself an eigenvalue (K − σM singular) is moved just
// below it, since the band holds the modes below F.
InertiaCount count_modes_below(const SolverSpec& s, const GeneralizedProblem& problem,
                               SolverBackend& backend, double sigma) {
  auto count = backend.count_below(problem, s.request, sigma);
  if (count && count->singular) count = backend.count_below(problem, s.request, sigma * (1 - 1e-9));
  if (!count)
    throw band_error(s, fmt::format("backend '{}' cannot count eigenvalues by inertia, which "
                                    "a frequency band needs; ask for solver.modes instead",
                                    s.backend));
  return *count;
}

// The zero modes of a free part are computed within their rounding floor of 0, on either side;
// a count at σ below twice that floor may or may not include them, so such a band is refused.
void refuse_band_within_rounding(const SolverSpec& s, const GeneralizedProblem& problem,
                                 double sigma) {
  const double level = rigid_rounding_level(problem);
  if (sigma > 2 * level) return;
  const double f_level = std::sqrt(2 * level) / (2 * std::numbers::pi);
  throw band_error(
      s, fmt::format("{:g} Hz is within rounding of zero for this model: an eigenvalue below "
                     "λ = {:.3g} ({:.3g} Hz) cannot be told from the zero modes of a free part "
                     "(docs/validation.md); ask for a band above {:.3g} Hz",
                     *s.max_frequency_hz, 2 * level, f_level, f_level));
}

}  // namespace

std::optional<long long> resolve_frequency_band(Scenario& scenario, const Model& model,
                                                const AssembledSystem& system,
                                                SolverBackend& backend, const Registry& registry,
                                                std::ostream& log) {
  SolverSpec& s = scenario.solver;
  if (!s.max_frequency_hz) return std::nullopt;
  const double f = *s.max_frequency_hz;
  const double omega = 2 * std::numbers::pi * f;
  refuse_band_within_rounding(s, system.problem, omega * omega);
  const InertiaCount count = count_modes_below(s, system.problem, backend, omega * omega);
  if (count.below == 0)
    throw band_error(s, fmt::format("no mode lies below {:g} Hz (the inertia of K − σM at σ = "
                                    "(2π·{:g})² = {:.6g} has no negative pivot); raise it",
                                    f, f, omega * omega));
  s.request.modes = static_cast<int>(std::min<long long>(count.below, 1 << 30));
  check_resources(model_size(model), BackendInUse{backend, s.backend, s.request}, scenario,
                  registry, available_memory_bytes());
  fmt::print(log, "{}: {} modes below {:g} Hz (counted by inertia: {})\n", scenario.name,
             count.below, f, count.method);
  return count.below;
}

}  // namespace chladni
