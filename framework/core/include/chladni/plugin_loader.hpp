#pragma once
// Loading plugins (shared libraries with a chladni_plugin_entry, see plugin_api.hpp) into a
// registry at run time: from CHLADNI_PLUGIN_PATH and from a scenario's `plugins:` list; and
// run-time modules, the plugins chladni ships itself, opened only when they are needed.
#include <string>
#include <string_view>
#include <vector>

#include "chladni/diagnostics.hpp"
#include "chladni/plugin_error.hpp"
#include "chladni/registry.hpp"

namespace chladni {

/// One entry of a scenario's top-level `plugins:` list: a plugin file to load before the
/// components are checked.
struct PluginReference {
  std::string path;      ///< resolved against the scenario file's folder
  std::string written;   ///< as written in the scenario
  SourceMark mark;       ///< where it was written, for errors
  std::string key_path;  ///< "plugins[0]"
};

/// A plugin that was loaded and registered.
struct LoadedPlugin {
  std::string file;     ///< as found; also the origin of its entries
  std::string name;     ///< chladni_plugin_info::name
  std::string version;  ///< chladni_plugin_info::version
  std::size_t components = 0, backends = 0, writers = 0, node_sources = 0;
  bool module = false;  ///< a run-time module rather than a user's plugin
};

/// Every file named by a CHLADNI_PLUGIN_PATH-style list: colon-separated directories and files;
/// a directory stands for every `*.so` in it, in name order; empty items are skipped. Throws
/// PluginError for an item that does not exist.
std::vector<std::string> expand_plugin_path(std::string_view list);

/// Run-time modules are plugins that come with chladni (in the build, lib/chladni/modules; see
/// docs/architecture.md) and keep heavy libraries (PETSc, MPI) out of every run that does not use
/// them. A module's file name says what it provides, so nothing needs to be opened to know it:
/// libchladni_backend_<name>.so provides the backend <name>.
inline constexpr std::string_view kBackendModulePrefix = "libchladni_backend_";

/// libchladni_nodes_<name>.so provides the node source <name> (the gmsh `mesh`).
inline constexpr std::string_view kNodeSourceModulePrefix = "libchladni_nodes_";

/// The backend a module file provides by its name (libchladni_backend_<name>.so gives <name>);
/// empty when the file name does not follow that convention.
std::string module_backend_name(std::string_view file);
/// The node source a module file provides by its name; empty when it follows no such convention.
std::string module_node_source_name(std::string_view file);

/// Loads plugins and keeps them loaded for the life of the process: their factories live in the
/// shared libraries, and libraries are never unloaded (as in LLVM), so nothing created from a
/// plugin can outlive its code.
class PluginLoader {
 public:
  /// Loads one plugin into `registry`, all or nothing: the plugin fills a scratch registry that
  /// is merged only when registration succeeds and adds something. A file that is already
  /// loaded is skipped. Throws PluginError naming the file.
  void load(const std::string& file, Registry& registry);
  /// Loads every plugin of a CHLADNI_PLUGIN_PATH-style list (see expand_plugin_path).
  void load_search_path(std::string_view list, Registry& registry);
  /// Loads a scenario's `plugins:`; every failure becomes a diagnostic at its entry's
  /// file:line:column, and all of them are thrown together as one InputError.
  void load_references(const std::vector<PluginReference>& references, Registry& registry);

  /// Makes the backends of the modules in a CHLADNI_MODULE_PATH-style list (see
  /// expand_plugin_path; files whose names do not follow the convention are skipped) known to
  /// `registry` by name, without opening any (Registry::add_module_backend). Throws PluginError
  /// for an item that does not exist.
  void add_modules(std::string_view list, Registry& registry);
  /// Opens the module that offers backend `name` (Registry::module_backend), if one does and no
  /// backend of that name is registered yet; returns whether it opened one. Throws PluginError
  /// naming the file, also when the module does not register the backend its name promises.
  bool open_backend_module(std::string_view name, Registry& registry);
  /// The same for the module that offers node source `name`.
  bool open_node_source_module(std::string_view name, Registry& registry);
  /// Opens every module not opened yet (for `chladni list`). A module that fails is left out
  /// and the others are still opened; returns the failures' messages.
  std::vector<std::string> open_all_modules(Registry& registry);

  /// The plugins loaded so far, in order.
  const std::vector<LoadedPlugin>& loaded() const { return loaded_; }

 private:
  bool already_loaded(const std::string& file) const;
  /// What a module promises by its file name, checked when it is opened.
  struct Promise {
    std::string name;
    bool node_source = false;  ///< a node source rather than a backend
  };
  /// load(); for a module (`promise` not null), which must register what its name promises.
  void load_file(const std::string& file, Registry& registry, const Promise* promise);
  std::vector<LoadedPlugin> loaded_;
  std::vector<std::string> canonical_files_;
};

}  // namespace chladni
