// Fixture plugin whose registration adds nothing.
#include "chladni/plugin_api.hpp"
#include "chladni/registry.hpp"

namespace {
void register_nothing(chladni::Registry&) {}
}  // namespace

CHLADNI_PLUGIN_ENTRY("fixture_registers_nothing", "1.0", register_nothing)
