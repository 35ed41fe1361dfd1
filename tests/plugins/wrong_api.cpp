// Fixture plugin built for plugin API 0: the host must refuse it without calling anything but
// the entry point.
#include <cstdlib>

#include "chladni/plugin_api.hpp"

namespace {
void must_not_be_called(chladni::Registry&) { std::abort(); }
}  // namespace

extern "C" CHLADNI_PLUGIN_EXPORT const chladni_plugin_info* chladni_plugin_entry(void) {
  static const chladni_plugin_info info{0, "fixture_wrong_api", "0.1", must_not_be_called};
  return &info;
}
