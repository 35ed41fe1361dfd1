#pragma once
// The tall-skinny products of block Gram–Schmidt and of Ritz vectors, C = QᵀY, Y −= Q·C and
// P = Q·S, through the BLAS
// (dgemm): Eigen's own kernels are compiled for the baseline x86-64 (SSE2) and are several times
// slower than OpenBLAS (docs/performance.md), which picks AVX2/AVX-512 kernels at run time and
// also serves CHOLMOD. Results are bit-identical run to run for a fixed BLAS thread count.
#include <Eigen/Dense>

namespace chladni::cholmod_lanczos {

using ConstMatrixRef = Eigen::Ref<const Eigen::MatrixXd>;

/// Qᵀ·Y.
Eigen::MatrixXd transpose_times(ConstMatrixRef Q, ConstMatrixRef Y);
/// Y −= Q·C.
void subtract_product(ConstMatrixRef Q, ConstMatrixRef C, Eigen::Ref<Eigen::MatrixXd> Y);
/// Q·S (the basis rotated onto Ritz vectors).
Eigen::MatrixXd times(ConstMatrixRef Q, ConstMatrixRef S);

}  // namespace chladni::cholmod_lanczos
