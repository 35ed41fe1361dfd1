// The one list of built-in node sources, components and backends. Adding a built-in means adding
// its folder to plugins/CMakeLists.txt and one line here; nothing registers itself behind your
// back. A backend that pulls in heavy libraries (slepc: PETSc, MPI) is a run-time module instead,
// opened only when it is chosen (plugins/CMakeLists.txt).
#include "register_builtin.hpp"

#include "anchor_spring/anchor_spring.hpp"
#include "backend_cholmod_lanczos/cholmod_lanczos_backend.hpp"
#include "backend_dense/dense_backend.hpp"
#include "beam_segment/beam_segment.hpp"
#include "chladni/registry.hpp"
#include "closed_wire/closed_wire.hpp"
#include "membrane_patch/membrane_patch.hpp"
#include "membrane_triangles/membrane_triangles.hpp"
#include "node_sources/node_sources.hpp"
#include "plate/plate.hpp"
#include "string/string.hpp"

namespace chladni {

void register_builtin(Registry& registry) {
  registry.add_node_source(lattice_source_entry());
  registry.add_node_source(chain_source_entry());
  registry.add_node_source(ring_source_entry());
  registry.add_component(membrane_patch_entry());
  registry.add_component(anchor_spring_entry());
  registry.add_component(string_entry());
  registry.add_component(beam_segment_entry());
  registry.add_component(closed_wire_entry());
  registry.add_component(membrane_triangles_entry());
  registry.add_component(plate_entry());
  registry.add_backend(cholmod_lanczos_backend_entry());
  registry.add_backend(dense_backend_entry());
}

}  // namespace chladni
