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
  std::vector<std::array<NodeId, 6>> quadratic;  ///< six-node triangles (order 2), or empty
};

/// Meshes the shape with target edge length shape.size. The same shape gives the same mesh on
/// every run: gmsh runs on one thread with a fixed random seed, and points are numbered in gmsh's
/// order. One mesh at a time per process (gmsh keeps global state). Throws std::runtime_error
/// with gmsh's message when gmsh fails (a self-intersecting outline, a hole outside).
TriangleMesh mesh_shape(const Shape& shape);

/// The six-node (P2) triangles of a linear mesh: a node at the midpoint of each edge's chord
/// (straight-sided elements on the inscribed polygon, as the linear mesh),
/// `triangles` replaced by the four linear sub-triangles of each and every boundary edge by its
/// two halves, so that figures and the membrane see a linear mesh of the same nodes.
TriangleMesh quadratic_mesh(const TriangleMesh& linear);

}  // namespace chladni::mesh
