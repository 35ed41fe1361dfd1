#include "backend_cholmod_lanczos/block/mass_matrix.hpp"

namespace chladni::cholmod_lanczos {
namespace {

bool is_diagonal(const SparseMatrix& M) {
  for (Eigen::Index j = 0; j < M.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(M, j); it; ++it)
      if (it.row() != j && it.value() != 0) return false;
  return true;
}

}  // namespace

MassMatrix::MassMatrix(const SparseMatrix& M) : M_(M) {
  if (!is_diagonal(M)) return;
  diagonal_ = M.diagonal();
  identity_ = (diagonal_.array() == 1.0).all();
}

Eigen::MatrixXd MassMatrix::times(ConstBlock Y) const {
  if (identity_) return Y;
  if (diagonal_.size() > 0) return diagonal_.asDiagonal() * Y;
  return M_ * Y;
}

Eigen::VectorXd MassMatrix::norms(ConstBlock Y) const {
  Eigen::VectorXd squares;
  if (identity_)
    squares = Y.colwise().squaredNorm().transpose();
  else if (diagonal_.size() > 0)
    squares = (Y.array().square().colwise() * diagonal_.array()).colwise().sum().transpose();
  else
    squares = Y.cwiseProduct(M_ * Y).colwise().sum().transpose();
  return squares.cwiseMax(0.0).cwiseSqrt();
}

}  // namespace chladni::cholmod_lanczos
