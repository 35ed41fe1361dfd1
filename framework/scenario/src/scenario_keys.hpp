#pragma once
// The top-level keys the scenario reader handles itself. Private to the scenario layer.
#include <string>
#include <vector>

namespace chladni {

const std::vector<std::string>& reader_section_keys();

}  // namespace chladni
