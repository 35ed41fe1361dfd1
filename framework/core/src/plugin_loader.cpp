#include "chladni/plugin_loader.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

#include "chladni/plugin_api.hpp"

namespace chladni {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& file, std::string_view what) {
  throw PluginError(fmt::format("plugin '{}' {}", file, what));
}

// dlopen's own message for a text file is "invalid ELF header" or "file too short"; a plain
// statement of what is wrong is clearer, so the file's first bytes are checked first.
bool has_elf_header(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, 4> magic{};
  in.read(magic.data(), magic.size());
  return in && magic == std::array<char, 4>{'\x7f', 'E', 'L', 'F'};
}

void check_file(const std::string& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(file, "not found");
  if (fs::is_directory(file, ec)) fail(file, "is a directory, not a plugin file");
  if (!has_elf_header(file)) fail(file, "is not a shared library");
}

// RTLD_NOW: an unresolved symbol is an error now, not a crash in the middle of a run.
// RTLD_LOCAL: one plugin's symbols cannot capture another's.
void* open_library(const std::string& file) {
  dlerror();
  void* handle = dlopen(fs::absolute(file).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    fail(file, fmt::format("cannot be loaded: {}", why ? why : "unknown dlopen error"));
  }
  return handle;
}

const chladni_plugin_info& plugin_info(void* handle, const std::string& file) {
  void* symbol = dlsym(handle, CHLADNI_PLUGIN_ENTRY_SYMBOL);
  if (!symbol)
    fail(file, "has no entry point '" CHLADNI_PLUGIN_ENTRY_SYMBOL
               "' (define it with CHLADNI_PLUGIN_ENTRY from chladni/plugin_api.hpp)");
  const auto entry = reinterpret_cast<chladni_plugin_entry_fn>(symbol);
  const chladni_plugin_info* info = entry();
  if (!info) fail(file, "returned no plugin information from " CHLADNI_PLUGIN_ENTRY_SYMBOL "()");
  // Only api_version may be read before it is checked: the rest of the struct may differ.
  if (info->api_version != CHLADNI_PLUGIN_API_VERSION)
    fail(file, fmt::format("was built for chladni plugin API {}; this chladni supports API {}",
                           info->api_version, CHLADNI_PLUGIN_API_VERSION));
  if (!info->register_fn) fail(file, "has no registration function");
  return *info;
}

Registry register_into_scratch(const chladni_plugin_info& info, const std::string& file) {
  Registry scratch;
  scratch.set_origin(file);
  try {
    info.register_fn(scratch);
  } catch (const std::exception& e) {
    fail(file, fmt::format("failed while registering: {}", e.what()));
  } catch (...) {
    fail(file, "failed while registering: an exception that is not a std::exception");
  }
  if (scratch.components().empty() && scratch.backends().empty() && scratch.writers().empty() &&
      scratch.node_sources().empty())
    fail(file, "registered no component, backend or output writer");
  return scratch;
}

std::string text_or(const char* s, const char* fallback) { return s && *s ? s : fallback; }

std::vector<std::string> shared_libraries_in(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".so" && !e.is_directory()) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

namespace {

// What lies between `prefix` and ".so" in the file's name, or nothing.
std::string name_after(std::string_view file, std::string_view prefix) {
  const std::string name = fs::path(file).filename().string();
  constexpr std::string_view suffix = ".so";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return {};
  return name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
}

}  // namespace

std::string module_backend_name(std::string_view file) {
  return name_after(file, kBackendModulePrefix);
}

std::string module_node_source_name(std::string_view file) {
  return name_after(file, kNodeSourceModulePrefix);
}

std::vector<std::string> expand_plugin_path(std::string_view list) {
  std::vector<std::string> files;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(':', start), list.size());
    const std::string item(list.substr(start, end - start));
    start = end + 1;
    if (item.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(item, ec)) {
      for (auto& f : shared_libraries_in(item)) files.push_back(std::move(f));
    } else if (fs::exists(item, ec)) {
      files.push_back(item);
    } else {
      fail(item, "not found");
    }
  }
  return files;
}

bool PluginLoader::already_loaded(const std::string& file) const {
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(file, ec).string();
  return std::find(canonical_files_.begin(), canonical_files_.end(), canonical) !=
         canonical_files_.end();
}

void PluginLoader::load(const std::string& file, Registry& registry) {
  load_file(file, registry, nullptr);
}

void PluginLoader::load_file(const std::string& file, Registry& registry, const Promise* promise) {
  if (already_loaded(file)) return;  // e.g. on CHLADNI_PLUGIN_PATH and in the scenario
  check_file(file);
  void* handle = open_library(file);
  const chladni_plugin_info& info = plugin_info(handle, file);
  Registry scratch = register_into_scratch(info, file);
  if (promise && !promise->node_source && !scratch.find_backend(promise->name))
    fail(file, fmt::format("is the module of backend '{}' by its name, but registers no such "
                           "backend",
                           promise->name));
  if (promise && promise->node_source && !scratch.find_node_source(promise->name))
    fail(file, fmt::format("is the module of node source '{}' by its name, but registers no "
                           "such node source",
                           promise->name));
  LoadedPlugin record{file,
                      text_or(info.name, "(unnamed)"),
                      text_or(info.version, ""),
                      scratch.components().size(),
                      scratch.backends().size(),
                      scratch.writers().size(),
                      scratch.node_sources().size(),
                      promise != nullptr};
  try {
    registry.merge(std::move(scratch));
  } catch (const RegistryError& e) {
    fail(file, fmt::format("cannot be registered: {}", e.what()));
  }
  loaded_.push_back(std::move(record));
  std::error_code ec;
  canonical_files_.push_back(fs::weakly_canonical(file, ec).string());
}

void PluginLoader::load_search_path(std::string_view list, Registry& registry) {
  for (const auto& file : expand_plugin_path(list)) load(file, registry);
}

void PluginLoader::load_references(const std::vector<PluginReference>& references,
                                   Registry& registry) {
  DiagnosticList problems;
  for (const auto& ref : references) {
    try {
      load(ref.path, registry);
    } catch (const PluginError& e) {
      problems.error(ref.mark, ref.key_path, e.what());
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

void PluginLoader::add_modules(std::string_view list, Registry& registry) {
  for (const auto& file : expand_plugin_path(list)) {
    const std::string path = fs::path(file).lexically_normal().string();
    if (std::string backend = module_backend_name(file); !backend.empty())
      registry.add_module_backend(std::move(backend), path);
    else if (std::string source = module_node_source_name(file); !source.empty())
      registry.add_module_node_source(std::move(source), path);
    // else another kind of module (MPI), or not a module
  }
}

bool PluginLoader::open_backend_module(std::string_view name, Registry& registry) {
  const ModuleBackend* module = registry.module_backend(name);
  if (!module) return false;
  const ModuleBackend wanted = *module;  // opening it ends the registry's offer
  const Promise promise{wanted.name, false};
  load_file(wanted.file, registry, &promise);
  return true;
}

bool PluginLoader::open_node_source_module(std::string_view name, Registry& registry) {
  const ModuleNodeSource* module = registry.module_node_source(name);
  if (!module) return false;
  const ModuleNodeSource wanted = *module;
  const Promise promise{wanted.name, true};
  load_file(wanted.file, registry, &promise);
  return true;
}

std::vector<std::string> PluginLoader::open_all_modules(Registry& registry) {
  std::vector<std::string> failures;
  const auto open = [&](const ModuleBackend& m, bool node_source) {
    try {
      const Promise promise{m.name, node_source};
      load_file(m.file, registry, &promise);
    } catch (const PluginError& e) {
      failures.push_back(e.what());
    }
  };
  for (const auto& m : registry.unopened_module_backends()) open(m, false);
  for (const auto& m : registry.unopened_module_node_sources()) open(m, true);
  return failures;
}

}  // namespace chladni
