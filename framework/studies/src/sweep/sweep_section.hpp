#pragma once
// Reading the scenario's `sweep:` section. Registered with the scenario reader by
// study_sections.cpp.
#include <optional>

#include "chladni/sweep_spec.hpp"
#include "chladni/yaml_values.hpp"

namespace chladni {

/// Every problem becomes a diagnostic of `reader`; nullopt when there is no section. The axis
/// names are checked against the scenario's parameters by the loader.
std::optional<SweepSpec> read_sweep_section(YamlReader& reader, const YAML::Node& node);

}  // namespace chladni
