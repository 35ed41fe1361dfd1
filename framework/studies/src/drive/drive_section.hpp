#pragma once
// Reading the scenario's `drive:` section. Registered with the scenario reader by
// study_sections.cpp.
#include <optional>

#include "chladni/drive_spec.hpp"
#include "chladni/yaml_values.hpp"

namespace chladni {

/// Every problem becomes a diagnostic of `reader`; nullopt when there is no section.
std::optional<DriveSpec> read_drive_section(YamlReader& reader, const YAML::Node& node);

}  // namespace chladni
