#pragma once
// The assembled symmetric generalized eigenproblem K x = λ M x over the free degrees of freedom.
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "chladni/node_model.hpp"

namespace chladni {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A mirror of the node geometry expressed on the unknowns: unknown d maps to image[d]. It is a
/// candidate only; it is a symmetry of the pencil when PᵀKP = K and PᵀMP = M (see
/// canonical_basis.hpp), which the framework checks before using it.
struct DofMirror {
  std::string name;  ///< "x", "y" or "diagonal"
  std::vector<Eigen::Index> image;
};

struct GeneralizedProblem {
  SparseMatrix K;  ///< symmetric positive semi-definite stiffness, both triangles stored
  SparseMatrix M;  ///< symmetric positive definite mass (lumped: diagonal)
  std::vector<NodeId> dof_node;   ///< node of each unknown
  std::vector<long long> node_dof;  ///< unknown of each node, -1 where the node is fixed
  bool mass_is_diagonal = true;
  /// Lattice mirrors that map free nodes to free nodes (set by assemble()); empty elsewhere.
  std::vector<DofMirror> mirrors;

  Eigen::Index unknowns() const { return K.rows(); }
};

}  // namespace chladni
