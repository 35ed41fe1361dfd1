#pragma once
// Reading the top-level `plugins:` list. Private to the scenario loader.
#include <yaml-cpp/yaml.h>

#include <vector>

#include "chladni/scenario.hpp"
#include "chladni/yaml_values.hpp"

namespace chladni {

/// The entries of `plugins:` (a list of file names), resolved against the folder of the
/// reader's file; malformed entries are reported to the reader and left out.
std::vector<PluginReference> read_plugin_references(const YAML::Node& node, YamlReader& reader);

}  // namespace chladni
