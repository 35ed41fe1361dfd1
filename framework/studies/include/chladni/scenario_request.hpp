#pragma once
// What a command asks of a study: the scenario file and what the command line changes in it.
// Reading it loads the scenario's `plugins:` and the chosen backend's module first, so that the
// scenario is checked against every entry it may name.
#include <optional>
#include <string>
#include <vector>

#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario.hpp"
#include "chladni/scenario_loader.hpp"

namespace chladni {

struct ScenarioRequest {
  std::string scenario;                        ///< the YAML file
  std::vector<std::string> set;                ///< NAME=VALUE, in order
  std::optional<std::string> backend;          ///< replaces solver.backend
  std::optional<int> modes;                    ///< replaces solver.modes
  std::optional<double> max_frequency_hz;      ///< every mode below it
  std::optional<double> min_frequency_hz;      ///< the band's lower end (--min-frequency-hz)
  std::optional<std::string> basis;            ///< canonical | solver
  std::optional<std::string> figures;          ///< replaces output.figures
  std::optional<int> figure_size;              ///< replaces output.figure_size
  std::vector<std::string> backend_arguments;  ///< PETSc-style options (-eps_tol 1e-12)
};

/// Loads the scenario's `plugins:` into the registry (before its components are checked against
/// it), opens the run-time module of the backend that the request or the scenario's
/// `solver.backend` chooses, if a module provides it, and returns the load options of the request
/// (--set, --backend, --modes, --max-frequency-hz, --basis) with the study sections.
LoadOptions prepare_load(Registry& registry, PluginLoader& plugins, const ScenarioRequest& request);

/// prepare_load(), then the scenario, with the request's output and backend changes applied.
/// Throws InputError with every problem found.
Scenario read_scenario(Registry& registry, PluginLoader& plugins, const ScenarioRequest& request);

/// The result directory a study writes: `chosen` (--out), or out/<scenario name><suffix>.
std::string result_dir(const std::string& chosen, const std::string& scenario_name,
                       const std::string& suffix = "");

/// When the default folder differs from the name it comes from (separators, `..`, spaces
/// replaced), a note that says which folder was chosen; nullopt otherwise or with --out.
std::optional<std::string> result_dir_note(const std::string& chosen,
                                           const std::string& scenario_name,
                                           const std::string& suffix = "");

}  // namespace chladni
