#pragma once
// The component plugin interface. A component is created from validated parameters, may create
// its own nodes, and contributes stiffness and mass entries through an AssemblySink.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "chladni/assembly_sink.hpp"
#include "chladni/node_model.hpp"
#include "chladni/parameter.hpp"

namespace chladni {

/// A physical part of a model (a sheet, a spring, a beam): created by its registry factory
/// from validated parameters, once per scenario entry.
class Component {
 public:
  virtual ~Component() = default;
  /// Creates nodes the component owns (a chain, a ring), named after the component. Called for
  /// every component, in scenario order, before any selection is resolved.
  virtual void declare_nodes(NodeModel& /*model*/) {}
  /// Adds this component's K and M entries. Selections are resolved with model.resolve().
  /// Assembly calls it twice (once to count each column's entries, once to place them), so it
  /// must give the same entries every time; one that does not is refused.
  virtual void assemble(const NodeModel& model, AssemblySink& sink) const = 0;
  /// Nodes the component holds still (a membrane's fixed edges): they are dropped from the
  /// unknowns, as the scenario's `fixed:` nodes are. Called once every node is declared.
  virtual std::vector<NodeId> fixed_nodes(const NodeModel& /*model*/) const { return {}; }
};

/// Creates a component from parameters already checked against its schema.
using ComponentFactory = std::function<std::unique_ptr<Component>(const ParamSet&)>;

}  // namespace chladni
