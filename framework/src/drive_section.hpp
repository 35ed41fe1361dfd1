#pragma once
// Reading the scenario's `drive:` section. Private to the scenario loader.
#include <optional>

#include "chladni/drive_spec.hpp"
#include "yaml_values.hpp"

namespace chladni {

/// Every problem becomes a diagnostic of `reader`; nullopt when there is no section.
std::optional<DriveSpec> read_drive_section(YamlReader& reader, const YAML::Node& node);

}  // namespace chladni
