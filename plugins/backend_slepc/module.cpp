// The slepc backend as the run-time module libchladni_backend_slepc.so (CMakeLists.txt): its one
// entry point. The program opens it only when the backend is chosen or listed.
#include "backend_slepc/slepc_backend.hpp"
#include "chladni/plugin_api.hpp"

namespace {

void register_slepc(chladni::Registry& registry) {
  registry.add_backend(chladni::slepc_backend_entry());
}

}  // namespace

CHLADNI_PLUGIN_ENTRY("slepc", CHLADNI_VERSION, register_slepc)
