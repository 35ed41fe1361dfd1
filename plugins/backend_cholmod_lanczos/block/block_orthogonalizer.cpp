#include "backend_cholmod_lanczos/block/block_orthogonalizer.hpp"

#include <Eigen/Eigenvalues>

namespace chladni::cholmod_lanczos {
namespace {

/// A column whose M-norm falls below this fraction of its norm before the projections is
/// rounding noise: at 1e-11 it has lost all but ~5 significant digits to cancellation.
constexpr double kDeflation = 1e-11;
/// Eigenvalues of the scaled Gram matrix below this mark numerically dependent columns; keeping
/// them would amplify the block's rounding errors (and its loss of orthogonality to the basis)
/// by more than 1e7.
constexpr double kDependent = 1e-14;
/// Below this smallest Gram eigenvalue SVQB amplifies the loss of orthogonality to the basis by
/// more than 100 (1/√1e-4), so the block gets one more Gram–Schmidt pass.
constexpr double kIllConditioned = 1e-4;
/// DGKS: a column that kept less than this fraction of its norm in a pass is projected again.
constexpr double kReorthogonalize = 0.7071;

}  // namespace

BlockOrthogonalizer::BlockOrthogonalizer(const SparseMatrix& M, const TeamProducts& products,
                                         std::uint64_t seed)
    : mass_(M), products_(products), engine_(seed) {}

Eigen::MatrixXd BlockOrthogonalizer::project_out(ConstBasis basis, Eigen::MatrixXd& Y) const {
  if (basis.cols() == 0) return Eigen::MatrixXd(0, Y.cols());
  const Eigen::MatrixXd C = mass_.identity() ? products_.transpose_times(basis, Y)
                                             : products_.transpose_times(basis, mass_.times(Y));
  products_.subtract_product(basis, C, Y);
  return C;
}

/// One pass against the whole basis; true when the DGKS test asks for another.
bool BlockOrthogonalizer::global_pass(ConstBasis basis, Eigen::MatrixXd& Y, Coefficients& c) const {
  const Eigen::VectorXd before = mass_.norms(Y);
  c.C += project_out(basis, Y);
  ++c.passes;
  const Eigen::VectorXd after = mass_.norms(Y);
  return (after.array() < kReorthogonalize * before.array()).any();
}

/// Seeded uniform columns, M-normalised so that they enter SVQB on the same footing as the rest.
Eigen::MatrixXd BlockOrthogonalizer::random_columns(Eigen::Index n, Eigen::Index count) {
  Eigen::MatrixXd X(n, count);
  for (Eigen::Index j = 0; j < count; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      X(i, j) = static_cast<double>(engine_() >> 11) * 0x1.0p-53 - 0.5;
  const Eigen::VectorXd norms = mass_.norms(X);
  for (Eigen::Index j = 0; j < count; ++j) X.col(j) /= norms[j];
  return X;
}

/// Y_in = Y_out·R with Y_out M-orthonormal: Y_out = Y·D·U·Σ^{-1/2} from D·G·D = U·Σ·Uᵀ, G = YᵀMY,
/// D = diag(G)^{-1/2}. Columns with M-norm below drop_below are treated as zero; the directions
/// lost (Σ tiny) are refilled with random columns that the caller orthogonalizes once more.
Eigen::MatrixXd BlockOrthogonalizer::svqb(Eigen::MatrixXd& Y, const Eigen::VectorXd& drop_below,
                                          int& replaced, double& smallest) {
  const Eigen::Index b = Y.cols();
  const Eigen::MatrixXd G = mass_.identity() ? products_.transpose_times(Y, Y)
                                             : products_.transpose_times(Y, mass_.times(Y));
  Eigen::VectorXd d(b), d_inverse(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    const double norm = std::sqrt(std::max(G(j, j), 0.0));
    const bool keep = norm > drop_below[j] && norm > 0;
    d[j] = keep ? 1 / norm : 0;
    d_inverse[j] = keep ? norm : 0;
  }
  const Eigen::MatrixXd scaled = d.asDiagonal() * G * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const Eigen::VectorXd& sigma = eig.eigenvalues();  // ascending: the lost directions come first
  Eigen::Index lost = 0;
  while (lost < b && !(sigma[lost] > kDependent)) ++lost;
  const Eigen::Index kept = b - lost;
  smallest = kept > 0 ? sigma[lost] : 0;
  const Eigen::MatrixXd U = eig.eigenvectors().rightCols(kept);
  const Eigen::ArrayXd root = sigma.tail(kept).array().sqrt();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(b, b);
  R.topRows(kept) = root.matrix().asDiagonal() * U.transpose() * d_inverse.asDiagonal();
  const Eigen::MatrixXd transform = d.asDiagonal() * U * root.inverse().matrix().asDiagonal();
  Eigen::MatrixXd out = products_.times(Y, transform);  // n x kept, through the BLAS
  if (lost > 0) {
    out.conservativeResize(Eigen::NoChange, b);
    out.rightCols(lost) = random_columns(Y.rows(), lost);
  }
  Y.swap(out);
  replaced += static_cast<int>(lost);
  return R;
}

BlockOrthogonalizer::Coefficients BlockOrthogonalizer::orthogonalize(ConstBasis basis,
                                                                     Eigen::Index local_first,
                                                                     Eigen::MatrixXd& Y) {
  Coefficients c;
  const Eigen::Index cols = basis.cols();
  const Eigen::VectorXd drop = kDeflation * mass_.norms(Y);
  c.C = Eigen::MatrixXd::Zero(cols, Y.cols());
  if (local_first > 0)
    c.C.bottomRows(cols - local_first) = project_out(basis.rightCols(cols - local_first), Y);
  if (global_pass(basis, Y, c)) global_pass(basis, Y, c);
  double smallest = 0;
  c.R = svqb(Y, drop, c.replaced, smallest);
  if (c.replaced == 0 && smallest >= kIllConditioned) return c;
  // Random replacements, or a block made orthonormal by a large amplification, need another
  // pass; its coefficients for the replacements meet R's zero rows and so drop out of C.
  Coefficients again;
  again.C = Eigen::MatrixXd::Zero(cols, Y.cols());
  global_pass(basis, Y, again);
  const Eigen::MatrixXd R2 =
      svqb(Y, Eigen::VectorXd::Constant(Y.cols(), kDeflation), again.replaced, smallest);
  if (cols > 0) c.C.noalias() += again.C * c.R;
  c.R = R2 * c.R;
  c.passes += again.passes;
  c.replaced += again.replaced;
  return c;
}

}  // namespace chladni::cholmod_lanczos
