#pragma once
// Loading plugins (shared libraries with a chladni_plugin_entry, see plugin_api.hpp) into a
// registry at run time: from CHLADNI_PLUGIN_PATH and from a scenario's `plugins:` list.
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
};

/// Every file named by a CHLADNI_PLUGIN_PATH-style list: colon-separated directories and files;
/// a directory stands for every `*.so` in it, in name order; empty items are skipped. Throws
/// PluginError for an item that does not exist.
std::vector<std::string> expand_plugin_path(std::string_view list);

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

  /// The plugins loaded so far, in order.
  const std::vector<LoadedPlugin>& loaded() const { return loaded_; }

 private:
  bool already_loaded(const std::string& file) const;
  std::vector<LoadedPlugin> loaded_;
  std::vector<std::string> canonical_files_;
};

}  // namespace chladni
