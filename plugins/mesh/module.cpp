// The `mesh` node source as a run-time module (libchladni_nodes_mesh.so): gmsh is GPL-2+ and
// large, so it is linked into this module only, which chladni opens when a scenario's `nodes:`
// name `type: mesh` (or for `chladni list`); a lattice run never loads it.
#include "chladni/plugin_api.hpp"
#include "chladni/registry.hpp"
#include "mesh/mesh_source.hpp"

namespace {

void register_mesh(chladni::Registry& registry) {
  registry.add_node_source(chladni::mesh::mesh_source_entry());
}

}  // namespace

CHLADNI_PLUGIN_ENTRY("mesh", CHLADNI_VERSION, register_mesh)
