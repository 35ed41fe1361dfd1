#pragma once
// `chladni drive`: the response to a harmonic point force (docs/driven-response.md).
#include <optional>
#include <string>
#include <vector>

#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "commands.hpp"

namespace chladni::cli {

struct DriveArgs : ScenarioArgs {
  std::string out;  ///< empty: out/<scenario name>_drive
  std::optional<std::string> at, node, lattice, frequency_range, rayleigh, method;
  std::vector<std::string> probes;  ///< "X,Y"
  std::vector<double> frequency_hz;
  std::optional<int> mode, residual_terms;
  std::optional<double> zeta, force;
  bool no_residual_correction = false;  ///< --no-residual-correction
  bool progress = false;                ///< --progress: a status line also on a pipe
};

/// Loads the scenario's `plugins:` into `registry` first, as `chladni run` does.
int drive_command(Registry& registry, PluginLoader& plugins, const DriveArgs& args);

}  // namespace chladni::cli
