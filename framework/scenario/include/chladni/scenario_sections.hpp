#pragma once
// Top-level scenario sections owned by layers above the reader (a study's `sweep:` or `drive:`).
// The reader knows none of them by name: a study registers its key and a reader function, and
// the loader hands it the section's YAML node and stores what it returns in Scenario::sections.
#include <any>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "chladni/diagnostics.hpp"

namespace YAML {
class Node;
}

namespace chladni {

class YamlReader;

/// What a section reader may look at besides its own node.
struct SectionContext {
  const std::vector<std::string>& parameter_names;  ///< the scenario's `parameters:`
  DiagnosticList& diagnostics;  ///< the load's list: problems found across sections
};

/// Reads one section. Every problem becomes a diagnostic of `reader` (or of the context's list);
/// the result is stored under the section's key, and nullopt stores nothing. `node` is null when
/// the scenario has no such section.
using SectionReader = std::function<std::optional<std::any>(
    YamlReader& reader, const YAML::Node& node, const SectionContext& context)>;

struct SectionEntry {
  std::string key;  ///< the top-level key, e.g. "sweep"
  SectionReader read;
};

/// The sections a loader accepts beyond the model, solver and output (LoadOptions::sections).
class ScenarioSections {
 public:
  /// Throws std::invalid_argument for a key taken by the reader itself or by another section.
  void add(std::string key, SectionReader read);
  const std::vector<SectionEntry>& entries() const { return entries_; }

 private:
  std::vector<SectionEntry> entries_;
};

}  // namespace chladni
