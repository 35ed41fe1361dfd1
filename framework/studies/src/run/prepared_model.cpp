#include "chladni/prepared_model.hpp"

#include <chrono>

#include "chladni/resource_guard.hpp"
#include "chladni/stopwatch.hpp"

namespace chladni {
namespace {

using Clock = SteadyClock;

void guard(const ProblemSize& size, const Scenario& scenario, const Registry& registry,
           const SolverBackend& backend, std::optional<double> memory) {
  const BackendInUse in_use{backend, scenario.solver.backend, scenario.solver.request};
  check_resources(size, in_use, scenario, registry, memory);
}

}  // namespace

void check_declared_size(const Scenario& scenario, const Registry& registry,
                         const SolverBackend& backend) {
  guard(scenario_size(scenario, registry), scenario, registry, backend, available_memory_bytes());
}

PreparedModel prepare_model(const Scenario& scenario, const Registry& registry,
                            SolverBackend& backend, const PrepareOptions& options) {
  const auto start = Clock::now();
  // One reading of the free memory for both guards: the second must judge the model against the
  // same budget as the first, not against what the build itself has taken.
  const auto memory = available_memory_bytes();
  guard(scenario_size(scenario, registry), scenario, registry, backend, memory);
  PreparedModel prepared{[&] {
                           const ProgressPhase phase(options.progress, "build");  // meshing
                           return build_model(scenario, registry, node_limit());
                         }(),
                         {}};
  guard(model_size(prepared.model), scenario, registry, backend, memory);
  check_backend_limits(model_size(prepared.model),
                       {backend, scenario.solver.backend, scenario.solver.request}, scenario,
                       registry);
  prepared.build_seconds = seconds_since(start);
  const auto assembly_start = Clock::now();
  RowOwnership rows;
  if (options.backend_rows)
    rows = [&backend](long long unknowns) { return backend.owned_rows(unknowns); };
  prepared.system = assemble_scenario(scenario, prepared.model, rows, options.progress);
  prepared.assembly_seconds = seconds_since(assembly_start);
  return prepared;
}

}  // namespace chladni
