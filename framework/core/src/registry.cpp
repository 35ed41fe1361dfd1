#include "chladni/registry.hpp"

#include <fmt/format.h>

#include "chladni/suggest.hpp"

namespace chladni {
namespace {

/// The entry's name, and its aliases when it has any (backends).
template <class Entry>
std::vector<std::string_view> names_of(const Entry& e) {
  std::vector<std::string_view> names{e.name};
  if constexpr (requires { e.aliases; })
    for (const auto& a : e.aliases) names.emplace_back(a);
  return names;
}

template <class Entry>
const Entry* find_entry(const std::vector<Entry>& entries, std::string_view name) {
  for (const auto& e : entries)
    for (std::string_view n : names_of(e))
      if (n == name) return &e;
  return nullptr;
}

template <class Entry>
std::vector<std::string> entry_names(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const auto& e : entries) names.push_back(e.name);
  return names;
}

template <class Entry>
void check_new(const std::vector<Entry>& entries, const Entry& entry, std::string_view what) {
  if (entry.name.empty()) throw RegistryError(fmt::format("a {} needs a name", what));
  const std::vector<std::string_view> names = names_of(entry);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty())
      throw RegistryError(fmt::format("{} '{}' has an empty alias", what, entry.name));
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == names[i])
        throw RegistryError(fmt::format("{} '{}' (from {}) names '{}' twice", what, entry.name,
                                        entry.origin, names[i]));
    if (const Entry* old = find_entry(entries, names[i]))
      throw RegistryError(
          fmt::format("duplicate {} name '{}' (from {}; already registered by {}{})", what,
                      names[i], entry.origin, old->origin,
                      old->name == names[i] ? "" : fmt::format(" as an alias of '{}'", old->name)));
  }
}

template <class Entry>
void add_entry(std::vector<Entry>& entries, Entry entry, std::string_view what,
               const std::string& origin) {
  if (!origin.empty()) entry.origin = origin;
  check_new(entries, entry, what);
  entries.push_back(std::move(entry));
}

}  // namespace

void Registry::add_component(ComponentEntry entry) {
  add_entry(components_, std::move(entry), "component", origin_);
}
void Registry::add_backend(BackendEntry entry) {
  add_entry(backends_, std::move(entry), "backend", origin_);
}

void Registry::add_writer(WriterEntry entry) {
  add_entry(writers_, std::move(entry), "output writer", origin_);
}

void Registry::add_node_source(NodeSourceEntry entry) {
  add_entry(node_sources_, std::move(entry), "node source", origin_);
}

void Registry::merge(Registry other) {
  // Check everything first: all or nothing.
  for (const auto& e : other.components_) check_new(components_, e, "component");
  for (const auto& e : other.backends_) check_new(backends_, e, "backend");
  for (const auto& e : other.writers_) check_new(writers_, e, "output writer");
  for (const auto& e : other.node_sources_) check_new(node_sources_, e, "node source");
  for (auto& e : other.components_) components_.push_back(std::move(e));
  for (auto& e : other.backends_) backends_.push_back(std::move(e));
  for (auto& e : other.writers_) writers_.push_back(std::move(e));
  for (auto& e : other.node_sources_) node_sources_.push_back(std::move(e));
}

const WriterEntry* Registry::find_writer(std::string_view name) const {
  return find_entry(writers_, name);
}
const WriterEntry& Registry::writer(std::string_view name) const {
  if (const auto* e = find_writer(name)) return *e;
  throw RegistryError(unknown_name_message("output writer", name, writer_names()));
}
std::vector<std::string> Registry::writer_names() const { return entry_names(writers_); }

const NodeSourceEntry* Registry::find_node_source(std::string_view name) const {
  return find_entry(node_sources_, name);
}
const NodeSourceEntry& Registry::node_source(std::string_view name) const {
  if (const auto* e = find_node_source(name)) return *e;
  throw RegistryError(unknown_name_message("node source", name, node_source_names()));
}
std::vector<std::string> Registry::node_source_names() const {
  std::vector<std::string> names = entry_names(node_sources_);
  for (const auto& m : unopened_module_node_sources()) names.push_back(m.name);
  return names;
}

void Registry::add_module_node_source(std::string name, std::string file) {
  if (name.empty() || find_node_source(name) || find_entry(module_node_sources_, name)) return;
  module_node_sources_.push_back({std::move(name), std::move(file)});
}

const ModuleNodeSource* Registry::module_node_source(std::string_view name) const {
  return find_node_source(name) ? nullptr : find_entry(module_node_sources_, name);
}

std::vector<ModuleNodeSource> Registry::unopened_module_node_sources() const {
  std::vector<ModuleNodeSource> unopened;
  for (const auto& m : module_node_sources_)
    if (!find_node_source(m.name)) unopened.push_back(m);
  return unopened;
}

const ComponentEntry* Registry::find_component(std::string_view name) const {
  return find_entry(components_, name);
}
const BackendEntry* Registry::find_backend(std::string_view name) const {
  return find_entry(backends_, name);
}

const ComponentEntry& Registry::component(std::string_view name) const {
  if (const auto* e = find_component(name)) return *e;
  throw RegistryError(unknown_name_message("component", name, component_names()));
}
const BackendEntry& Registry::backend(std::string_view name) const {
  if (const auto* e = find_backend(name)) return *e;
  throw RegistryError(unknown_name_message("backend", name, backend_names_and_aliases()));
}

std::vector<std::string> Registry::component_names() const { return entry_names(components_); }
std::vector<std::string> Registry::backend_names() const {
  std::vector<std::string> names = entry_names(backends_);
  for (const auto& m : unopened_module_backends()) names.push_back(m.name);
  return names;
}

void Registry::add_module_backend(std::string name, std::string file) {
  if (name.empty() || find_backend(name) || find_entry(module_backends_, name)) return;
  module_backends_.push_back({std::move(name), std::move(file)});
}

const ModuleBackend* Registry::module_backend(std::string_view name) const {
  return find_backend(name) ? nullptr : find_entry(module_backends_, name);
}

std::vector<ModuleBackend> Registry::unopened_module_backends() const {
  std::vector<ModuleBackend> unopened;
  for (const auto& m : module_backends_)
    if (!find_backend(m.name)) unopened.push_back(m);
  return unopened;
}

std::vector<std::string> Registry::backend_names_and_aliases() const {
  std::vector<std::string> names;
  for (const auto& b : backends_)
    for (std::string_view n : names_of(b)) names.emplace_back(n);
  for (const auto& m : unopened_module_backends()) names.push_back(m.name);
  return names;
}

std::string Registry::default_backend_name() const {
  const BackendEntry* chosen = backends_.empty() ? nullptr : &backends_.front();
  for (const auto& b : backends_)
    if (b.is_default) {
      chosen = &b;
      break;
    }
  if (!chosen) return {};
  return chosen->aliases.empty() ? chosen->name : chosen->aliases.front();
}

}  // namespace chladni
