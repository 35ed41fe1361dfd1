#pragma once
// A built model: the node model, the component instances and the fixed nodes of a scenario.
#include <memory>
#include <string>
#include <vector>

#include "chladni/component.hpp"
#include "chladni/node_model.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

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
Model build_model(const Scenario& scenario, const Registry& registry,
                  std::size_t max_nodes = static_cast<std::size_t>(-1));

}  // namespace chladni
