#pragma once
// The chladni command-line commands. Each returns the process exit code.
#include <optional>
#include <string>
#include <vector>

#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario_loader.hpp"

namespace chladni::cli {

/// Exit codes, documented in docs/reliability.md and README.md.
enum ExitCode : int {
  kOk = 0,
  kInternalError = 1,
  kInputError = 2,
  kNotConverged = 3,
  kOutputError = 4,
};

struct ScenarioArgs {
  std::string scenario;
  std::vector<std::string> set;  ///< NAME=VALUE
  std::optional<std::string> backend;
  std::optional<int> modes;
  std::optional<std::string> basis;  ///< --basis canonical|solver
};

struct RunArgs : ScenarioArgs {
  std::string out;  ///< empty: out/<scenario name>
  std::optional<std::string> figures;
  std::optional<int> figure_size;
  std::vector<int> animate;  ///< modes superposed in an extra animation
  bool quiet = false;
  bool progress = false;  ///< --progress: a status line also when stderr is not a terminal
  std::vector<std::string> backend_arguments;  ///< PETSc-style options (-eps_tol 1e-12)
};

/// Prints every diagnostic and "N errors; nothing was run." to stderr.
void print_errors(const InputError& e);

/// Loads the scenario's `plugins:` into the registry (before its components are checked against
/// it), opens the run-time module of the backend that --backend or the scenario's
/// `solver.backend` chooses, if a module provides it, and returns the load options of the command
/// line (--set, --backend, --modes, --basis).
LoadOptions prepare_load(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args);

// run and check first load the scenario's `plugins:` into the registry.
int run_command(Registry& registry, PluginLoader& plugins, const RunArgs& args);
int check_command(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args);
/// Opens every run-time module first, so that every backend is listed with its options.
int list_command(Registry& registry, PluginLoader& plugins, bool json);

}  // namespace chladni::cli
