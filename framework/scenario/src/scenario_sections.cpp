#include "chladni/scenario_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "scenario_keys.hpp"

namespace chladni {

void ScenarioSections::add(std::string key, SectionReader read) {
  const auto& own = reader_section_keys();
  const bool taken = std::find(own.begin(), own.end(), key) != own.end() ||
                     std::any_of(entries_.begin(), entries_.end(),
                                 [&](const SectionEntry& e) { return e.key == key; });
  if (taken)
    throw std::invalid_argument(fmt::format("scenario section '{}' is already taken", key));
  entries_.push_back({std::move(key), std::move(read)});
}

}  // namespace chladni
