#pragma once
// Reading the scenario's `sweep:` section. Private to the scenario loader.
#include <optional>

#include "chladni/sweep_spec.hpp"
#include "yaml_values.hpp"

namespace chladni {

/// Every problem becomes a diagnostic of `reader`; nullopt when there is no section. The axis
/// names are checked against the scenario's parameters by the loader.
std::optional<SweepSpec> read_sweep_section(YamlReader& reader, const YAML::Node& node);

}  // namespace chladni
