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

InputError band_start_error(const SolverSpec& s, const std::string& text) {
  return InputError(s.min_frequency_mark, s.min_frequency_key, text);
}

double eigenvalue_of(double hz) {
  const double omega = 2 * std::numbers::pi * hz;
  return omega * omega;
}

// The inertia count below σ; a σ that is itself an eigenvalue (K − σM singular) is moved just
// below it, since the band [F₁, F₂) holds the modes from F₁ on and below F₂.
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

// The modes below F₁, which the band leaves out: the slicing backend starts its numbering there.
long long count_below_band(const SolverSpec& s, const GeneralizedProblem& problem,
                           SolverBackend& backend, long long below_top) {
  const double f = *s.min_frequency_hz;
  if (!backend.solves_intervals())
    throw band_start_error(
        s, fmt::format("backend '{}' cannot solve for a band without the modes below it; use "
                       "the default backend (cholmod_lanczos), or leave out the band's lower end",
                       s.backend));
  const long long below = count_modes_below(s, problem, backend, eigenvalue_of(f)).below;
  if (below == below_top)
    throw band_start_error(
        s, fmt::format("no mode lies in [{:g}, {:g}) Hz (K − σM has {} negative pivots at both "
                       "ends); widen the band",
                       f, *s.max_frequency_hz, below));
  return below;
}

}  // namespace

std::optional<long long> resolve_frequency_band(Scenario& scenario, const Model& model,
                                                const AssembledSystem& system,
                                                SolverBackend& backend, const Registry& registry,
                                                std::ostream& log) {
  SolverSpec& s = scenario.solver;
  if (!s.max_frequency_hz) return std::nullopt;
  const double f = *s.max_frequency_hz;
  const double top = eigenvalue_of(f);
  refuse_band_within_rounding(s, system.problem, top);
  const InertiaCount count = count_modes_below(s, system.problem, backend, top);
  if (count.below == 0)
    throw band_error(s, fmt::format("no mode lies below {:g} Hz (the inertia of K − σM at σ = "
                                    "(2π·{:g})² = {:.6g} has no negative pivot); raise it",
                                    f, f, top));
  const long long below =
      s.min_frequency_hz ? count_below_band(s, system.problem, backend, count.below) : 0;
  s.request.modes = static_cast<int>(std::min<long long>(count.below - below, 1 << 30));
  if (s.min_frequency_hz)
    s.request.interval = EigenvalueInterval{eigenvalue_of(*s.min_frequency_hz), top};
  check_resources(model_size(model), BackendInUse{backend, s.backend, s.request}, scenario,
                  registry, available_memory_bytes());
  if (s.min_frequency_hz)
    fmt::print(log, "{}: {} modes in [{:g}, {:g}) Hz, numbers {} to {} (counted by inertia: {})\n",
               scenario.name, count.below - below, *s.min_frequency_hz, f, below + 1, count.below,
               count.method);
  else
    fmt::print(log, "{}: {} modes below {:g} Hz (counted by inertia: {})\n", scenario.name,
               count.below, f, count.method);
  return count.below - below;
}

}  // namespace chladni
