// Fixture plugin: a new component and one whose name the built-ins already use.
#include "chladni/plugin_api.hpp"
#include "chladni/registry.hpp"

namespace {

using namespace chladni;

class Nothing final : public Component {
 public:
  void assemble(const NodeModel&, AssemblySink&) const override {}
};

ComponentEntry entry(std::string name) {
  return {std::move(name), "does nothing", ParamSchema{},
          [](const ParamSet&) { return std::make_unique<Nothing>(); }};
}

void register_duplicate(Registry& registry) {
  registry.add_component(entry("fixture_fresh_name"));
  registry.add_component(entry("membrane_patch"));
}

}  // namespace

CHLADNI_PLUGIN_ENTRY("fixture_duplicate", "1.0", register_duplicate)
