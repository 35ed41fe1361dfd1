#pragma once
// `chladni sweep`: a scenario over a grid or zip of parameter values, with mode tracking.
#include <optional>
#include <string>
#include <vector>

#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "commands.hpp"

namespace chladni::cli {

struct SweepArgs : ScenarioArgs {
  std::string out;                     ///< empty: out/<scenario name>_sweep
  std::vector<std::string> over;       ///< NAME=VALUES, replacing the scenario's sweep.over
  std::optional<std::string> combine;  ///< grid | zip
  std::optional<int> jobs;
  bool no_reuse = false;
  bool dry_run = false;
};

int sweep_command(Registry& registry, PluginLoader& plugins, const SweepArgs& args);

}  // namespace chladni::cli
