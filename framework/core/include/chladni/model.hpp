#pragma once
// A built model: the node model, the component instances and the fixed nodes of a scenario.
#include <memory>
#include <string>
#include <vector>

#include "chladni/component.hpp"
#include "chladni/node_model.hpp"
#include "chladni/registry.hpp"

namespace chladni {

/// One entry of `nodes:` (`sheet: {type: lattice, nx: 150, ny: 150}`), with parameters
/// validated against the node source's schema.
struct NodeSourceSpec {
  std::string type;  ///< the registered node source (`type:`, default lattice)
  std::string name;  ///< the group's name: the key under `nodes:`
  ParamSet params;
  SourceMark mark;
  std::string key_path;
};

/// One entry of `components:`, with parameters validated against the component's schema.
struct ComponentSpec {
  std::string type;
  std::string name;
  ParamSet params;
  SourceMark mark;
  std::string key_path;
};

/// What a model is made of, as read and checked from a scenario (the scenario layer fills it):
/// the only part of a scenario that model building, assembly and the memory guard see.
struct ModelSpec {
  std::string file;  ///< the scenario's path as given, for messages
  std::vector<NodeSourceSpec> node_sources;
  std::vector<ComponentSpec> components;
  std::vector<NodeSelection> fixed;
};

struct Model {
  NodeModel nodes;
  std::vector<std::unique_ptr<Component>> components;
  /// The scenario entry of each component (type, name, parameters and where they were written),
  /// so that problems found in the assembled matrices point at the component behind them.
  std::vector<ComponentSpec> specs;
  std::vector<NodeId> fixed;
};

/// Creates lattices, instantiates components, lets them declare their nodes, and checks every
/// node selection. Throws InputError with every problem found.
/// No node group may take the model past `max_nodes` (see resource_guard.hpp's node_limit()).
Model build_model(const ModelSpec& spec, const Registry& registry,
                  std::size_t max_nodes = static_cast<std::size_t>(-1));

}  // namespace chladni
