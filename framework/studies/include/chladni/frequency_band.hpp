#pragma once
// "Every mode up to F Hz": solver.max_frequency_hz (or --max-frequency-hz) asks for a band
// instead of a count. The count is found before the solve by Sylvester's law of inertia: the
// number of negative pivots of K − σM at σ = (2πF)² is the number of eigenvalues below σ.
#include <optional>
#include <ostream>

#include "chladni/assembler.hpp"
#include "chladni/model.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

/// With a band, sets scenario.solver.request.modes to the number of modes below it (printed to
/// `log`), after checking that the machine has the memory to solve for that many, and returns
/// the count; without one, returns nullopt and changes nothing. Throws InputError at the key
/// that asked when the backend cannot count by inertia or when no mode lies below F.
std::optional<long long> resolve_frequency_band(Scenario& scenario, const Model& model,
                                                const AssembledSystem& system,
                                                SolverBackend& backend, const Registry& registry,
                                                std::ostream& log);

}  // namespace chladni
