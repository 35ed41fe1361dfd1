#pragma once
// Meshing a Shape (or a user's .geo/.msh file) into linear triangles with gmsh's C++ API.
#include <array>
#include <vector>

#include "chladni/node_model.hpp"
#include "mesh/outline.hpp"

namespace chladni::mesh {

/// A triangle mesh in 0-based point indices: what NodeModel::add_surface takes.
struct TriangleMesh {
  std::vector<std::array<double, 2>> points;
  std::vector<std::array<NodeId, 3>> triangles;  ///< counter-clockwise
  std::vector<BoundaryPart> boundary;
};

/// Meshes the shape with target edge length shape.size. The same shape gives the same mesh on
/// every run: gmsh runs on one thread with a fixed random seed, and points are numbered in gmsh's
/// order. One mesh at a time per process (gmsh keeps global state). Throws std::runtime_error
/// with gmsh's message when gmsh fails (a self-intersecting outline, a hole outside).
TriangleMesh mesh_shape(const Shape& shape);

}  // namespace chladni::mesh
