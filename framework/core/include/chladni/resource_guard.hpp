#pragma once
// Refuses a problem too large for the machine before anything big is allocated: estimates the
// unknowns, the nonzeros and the memory of assembly and of the backend's solve, and compares
// them with the memory available.
#include <cstddef>
#include <optional>

#include "chladni/model.hpp"
#include "chladni/problem_size.hpp"
#include "chladni/registry.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

/// The node sources' nodes, from the scenario alone (nothing is built).
ProblemSize scenario_size(const ModelSpec& spec, const Registry& registry);
/// The built model's nodes and unknowns (fixed nodes excluded), before assembly.
ProblemSize model_size(const Model& model);

/// Bytes of the node model, the assembly's triplets and the sparse K and M.
double assembly_bytes(const ProblemSize& size);

/// Memory this process may still use: MemAvailable (/proc/meminfo), capped by a cgroup limit,
/// or the environment's CHLADNI_MEMORY_AVAILABLE (bytes, or with a K/M/G/T suffix), which wins
/// so that batch jobs and tests can state their own budget. nullopt when nothing is known.
std::optional<double> available_memory_bytes();

/// Most nodes a model may create within the available memory (components' own chains and rings
/// are checked against it as they are created).
std::size_t node_limit();

/// The backend a check is about: the object (for its estimate), its registry name and the
/// request it will solve.
struct BackendInUse {
  const SolverBackend& backend;
  const std::string& name;
  const SolverRequest& request;
};

/// Throws InputError (naming the model's file and its largest node source) when the estimated
/// need exceeds `available`; the message gives the estimate and the backend's own advice.
void check_resources(const ProblemSize& size, const BackendInUse& solver, const ModelSpec& spec,
                     const Registry& registry, std::optional<double> available);

/// Throws InputError (at the model's largest node source) when the backend refuses the built
/// model's unknowns (SolverBackend::refusal), as its solve would.
void check_backend_limits(const ProblemSize& built, const BackendInUse& solver,
                          const ModelSpec& spec, const Registry& registry);

}  // namespace chladni
