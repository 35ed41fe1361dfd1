#pragma once
// The registry: a plain object (not a singleton) that maps names to components and solver
// backends. Built-ins are added by register_builtin(); plugins add to the same object.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "chladni/component.hpp"
#include "chladni/parameter.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

struct ComponentEntry {
  std::string name;
  std::string description;
  ParamSchema schema;
  ComponentFactory factory;
  std::string origin = "built-in";  ///< "built-in" or the plugin file it came from
};

using BackendFactory = std::function<std::unique_ptr<SolverBackend>()>;

struct BackendEntry {
  std::string name;
  std::string description;
  ParamSchema schema;  ///< the backend's options (solver.options)
  BackendFactory factory;
  std::string origin = "built-in";
};

/// Thrown for an unknown or duplicate name; the message lists the valid names.
class RegistryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Registry {
 public:
  void add_component(ComponentEntry entry);  ///< throws RegistryError on a duplicate name
  void add_backend(BackendEntry entry);      ///< throws RegistryError on a duplicate name

  const ComponentEntry* find_component(std::string_view name) const;
  const BackendEntry* find_backend(std::string_view name) const;
  /// Throw RegistryError with the valid names and a did-you-mean.
  const ComponentEntry& component(std::string_view name) const;
  const BackendEntry& backend(std::string_view name) const;

  const std::vector<ComponentEntry>& components() const { return components_; }
  const std::vector<BackendEntry>& backends() const { return backends_; }
  std::vector<std::string> component_names() const;
  std::vector<std::string> backend_names() const;

 private:
  std::vector<ComponentEntry> components_;
  std::vector<BackendEntry> backends_;
};

/// Adds every built-in component and backend (defined in plugins/register_builtin.cpp).
void register_builtin(Registry& registry);

}  // namespace chladni
