#pragma once
// A basis of each cluster of repeated eigenvalues that does not depend on the solver, its start
// vector, the backend or the thread count. Within a cluster every M-orthonormal basis is equally
// valid, so chladni picks one by a rule (docs/driven-response.md, "The canonical basis"):
//  1. the pencil's mirror symmetries (checked exactly, PᵀKP = K, PᵀMP = M) are diagonalised one
//     after the other (x, y, then the diagonal of a square), splitting the cluster into modes that
//     are symmetric (+) or antisymmetric (−) under each;
//  2. what is still more than one-dimensional is rotated to diagonalise the fixed operator
//     diag((node id + 1)²) in the M-inner product, ascending.
// The result depends only on the cluster's eigenspace, not on the basis the solver returned.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "chladni/generalized_problem.hpp"
#include "chladni/lattice_mirrors.hpp"

namespace chladni {

class CanonicalBasis {
 public:
  /// Keeps the candidate mirrors that are exact symmetries of the pencil.
  CanonicalBasis(const GeneralizedProblem& problem, const std::vector<DofMirror>& candidates);

  /// Rotates the columns of `vectors` (M-orthonormal, ascending) within each cluster (ids as from
  /// cluster_ids) and returns each column's symmetry signature, e.g. "x+ y-" (empty when no
  /// mirror applies). The columns stay M-orthonormal; signs are left to the caller.
  std::vector<std::string> apply(Eigen::MatrixXd& vectors, const std::vector<int>& clusters) const;

  /// Names of the mirrors found to be symmetries ("x", "y", "diagonal").
  std::vector<std::string> symmetry_names() const;

 private:
  struct Block {
    Eigen::MatrixXd Q;
    std::string signature;
  };
  std::vector<Block> rotate_cluster(const Eigen::MatrixXd& Q) const;
  void split(const Block& block, const DofMirror& mirror, std::vector<Block>& out) const;
  Eigen::MatrixXd by_fixed_functional(const Eigen::MatrixXd& Q) const;
  Eigen::MatrixXd mirrored(const Eigen::MatrixXd& Q, const DofMirror& mirror) const;

  const GeneralizedProblem& problem_;
  std::vector<DofMirror> symmetries_;
};

}  // namespace chladni
