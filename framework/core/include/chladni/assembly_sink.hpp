#pragma once
// What a component sees of assembly: global node ids and local entries. It never sees the
// global matrix type, so the same component fills an Eigen matrix, a PETSc matrix or a test
// double.
#include <span>
#include <string_view>

#include "chladni/node_model.hpp"

namespace chladni {

/// Receives a component's stiffness and mass entries; the assembler drops fixed nodes.
class AssemblySink {
 public:
  virtual ~AssemblySink() = default;
  /// K(row, col) += value. Components keep K symmetric; the assembler checks.
  virtual void add_stiffness(NodeId row, NodeId col, double value) = 0;
  /// M(row, col) += value.
  virtual void add_mass(NodeId row, NodeId col, double value) = 0;
  /// Tags a node for figures and reports, e.g. "spring" for a node held by an anchor.
  virtual void mark_node(NodeId node, std::string_view tag) = 0;

  /// A spring of stiffness k between two nodes: k on both diagonals, -k off the diagonal.
  void add_spring(NodeId a, NodeId b, double k);
  /// A spring of stiffness k from a node to a fixed point.
  void add_ground_spring(NodeId a, double k) { add_stiffness(a, a, k); }
  /// A lumped mass at a node.
  void add_lumped_mass(NodeId a, double m) { add_mass(a, a, m); }
  /// A dense symmetric element matrix (row-major, nodes.size()² entries) scattered into K.
  void add_stiffness_element(std::span<const NodeId> nodes, std::span<const double> local);
};

}  // namespace chladni
