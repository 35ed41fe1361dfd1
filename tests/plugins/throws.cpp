// Fixture plugin that registers a component and then throws: the host's registry must stay as
// it was.
#include <stdexcept>

#include "chladni/plugin_api.hpp"
#include "chladni/registry.hpp"

namespace {

using namespace chladni;

class Nothing final : public Component {
 public:
  void assemble(const NodeModel&, AssemblySink&) const override {}
};

void register_then_throw(Registry& registry) {
  registry.add_component({"fixture_half_registered", "never merged", ParamSchema{},
                          [](const ParamSet&) { return std::make_unique<Nothing>(); }});
  throw std::runtime_error("the fixture's configuration file is missing");
}

}  // namespace

CHLADNI_PLUGIN_ENTRY("fixture_throws", "1.0", register_then_throw)
