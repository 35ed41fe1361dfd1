#pragma once
// The assembled symmetric generalized eigenproblem K x = λ M x over the free degrees of freedom.
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "chladni/node_model.hpp"

namespace chladni {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct GeneralizedProblem {
  SparseMatrix K;  ///< symmetric positive semi-definite stiffness, both triangles stored
  SparseMatrix M;  ///< symmetric positive definite mass (lumped: diagonal)
  std::vector<NodeId> dof_node;     ///< node of each unknown
  std::vector<long long> node_dof;  ///< unknown of each node, -1 where the node is fixed
  bool mass_is_diagonal = true;

  Eigen::Index unknowns() const { return K.rows(); }
};

}  // namespace chladni
