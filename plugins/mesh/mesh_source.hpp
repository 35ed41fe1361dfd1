#pragma once
// The `mesh` node source: an outline with holes, meshed into linear triangles by gmsh.
#include "chladni/node_source.hpp"

namespace chladni::mesh {

NodeSourceEntry mesh_source_entry();

}  // namespace chladni::mesh
