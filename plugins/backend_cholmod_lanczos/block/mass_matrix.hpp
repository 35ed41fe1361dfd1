#pragma once
// The mass matrix as the block method uses it: products M·Y and M-norms, done without the
// sparse product (and without n x b temporaries for the norms) when M is diagonal or the
// identity, as lumped masses make it: at 10⁶ unknowns each had been a noticeable part of a run
// (docs/performance.md).
#include <Eigen/Dense>

#include "chladni/generalized_problem.hpp"

namespace chladni::cholmod_lanczos {

class MassMatrix {
 public:
  using ConstBlock = Eigen::Ref<const Eigen::MatrixXd>;

  /// Keeps a reference to M, which must outlive this object.
  explicit MassMatrix(const SparseMatrix& M);

  bool identity() const { return identity_; }
  /// M·Y.
  Eigen::MatrixXd times(ConstBlock Y) const;
  /// The M-norms of Y's columns.
  Eigen::VectorXd norms(ConstBlock Y) const;

 private:
  const SparseMatrix& M_;
  Eigen::VectorXd diagonal_;  ///< M's diagonal when M is diagonal, else empty
  bool identity_ = false;
};

}  // namespace chladni::cholmod_lanczos
