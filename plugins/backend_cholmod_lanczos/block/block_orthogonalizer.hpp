#pragma once
// M-orthonormalization of a block of vectors against an M-orthonormal basis and within itself,
// the BLAS-3 kernel of the block Lanczos method (block_lanczos.hpp).
#include <Eigen/Dense>
#include <cstdint>
#include <random>

#include "backend_cholmod_lanczos/block/mass_matrix.hpp"
#include "backend_cholmod_lanczos/block/team_products.hpp"
#include "chladni/generalized_problem.hpp"

namespace chladni::cholmod_lanczos {

/// Block classical Gram–Schmidt followed by SVQB (Stathopoulos & Wu: the eigendecomposition of
/// the block's scaled Gram matrix), which, unlike a Cholesky QR, reveals rank deficiency.
///
/// The Lanczos vector is first orthogonalized against the last blocks (the three-term
/// recurrence, where all the large components are), then once against the whole basis; that
/// global pass is repeated only when it cancelled more than 1/√2 of a column (the DGKS test:
/// "twice is enough" needs the second pass only after heavy cancellation). Columns that are
/// numerically in the span of the basis and of the block's other columns are replaced by
/// seeded random vectors, so the Krylov block keeps its width when a direction deflates.
class BlockOrthogonalizer {
 public:
  using ConstBasis = Eigen::Ref<const Eigen::MatrixXd>;

  /// On return Y_in = basis·C + Y_out·R, with Y_out M-orthonormal and M-orthogonal to basis.
  struct Coefficients {
    Eigen::MatrixXd C;  ///< basis.cols() x b
    Eigen::MatrixXd R;  ///< b x b; zero rows for the columns that were replaced
    int replaced = 0;   ///< how many columns were replaced by random vectors
    int passes = 0;     ///< Gram–Schmidt passes over the whole basis
  };

  /// Keeps references to M and the products, which must outlive the orthogonalizer.
  BlockOrthogonalizer(const SparseMatrix& M, const TeamProducts& products, std::uint64_t seed);

  /// `basis` must be M-orthonormal; Y is overwritten by Y_out. Columns from `local_first` on
  /// are the recent blocks, projected out first.
  Coefficients orthogonalize(ConstBasis basis, Eigen::Index local_first, Eigen::MatrixXd& Y);

 private:
  Eigen::MatrixXd project_out(ConstBasis basis, Eigen::MatrixXd& Y) const;
  bool global_pass(ConstBasis basis, Eigen::MatrixXd& Y, Coefficients& c) const;
  Eigen::MatrixXd svqb(Eigen::MatrixXd& Y, const Eigen::VectorXd& drop_below, int& replaced,
                       double& smallest);
  Eigen::MatrixXd random_columns(Eigen::Index n, Eigen::Index count);

  MassMatrix mass_;
  const TeamProducts& products_;
  std::mt19937_64 engine_;
};

}  // namespace chladni::cholmod_lanczos
