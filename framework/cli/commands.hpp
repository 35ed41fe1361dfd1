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
  std::optional<double> max_frequency_hz;  ///< --max-frequency-hz: every mode below it
  std::optional<double> min_frequency_hz;  ///< --min-frequency-hz: the band's lower end
  std::optional<std::string> basis;        ///< --basis canonical|solver
  bool quiet = false;                      ///< -q: print nothing but errors
};

struct RunArgs : ScenarioArgs {
  std::string out;  ///< empty: out/<scenario name>
  std::optional<std::string> figures;
  std::optional<int> figure_size;
  std::vector<int> animate;  ///< modes superposed in an extra animation
  bool progress = false;     ///< --progress: a status line also when stderr is not a terminal
  std::vector<std::string> backend_arguments;  ///< PETSc-style options (-eps_tol 1e-12)
};

/// The values `--figures` and `output.figures` accept, each with what it draws.
const std::vector<std::pair<std::string, std::string>>& figure_choices();

/// "1 mode", "3 modes": a count with its noun in the right number (`many`, default noun + "s").
std::string count_of(long long n, const std::string& noun, const std::string& many = "");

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
