#include "backend_cholmod_lanczos/block/dense_kernels.hpp"

#include <limits>
#include <stdexcept>

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace chladni::cholmod_lanczos {
namespace {

int blas_int(Eigen::Index v) {
  if (v > std::numeric_limits<int>::max()) throw std::length_error("matrix too large for BLAS");
  return static_cast<int>(v);
}

/// C = alpha·op(A)·B + beta·C, op(A) = Aᵀ when `transpose`.
void gemm(bool transpose, ConstMatrixRef A, ConstMatrixRef B, double alpha, double beta,
          Eigen::Ref<Eigen::MatrixXd> C) {
  const Eigen::Index k = transpose ? A.rows() : A.cols();
  if (C.rows() == 0 || C.cols() == 0 || k == 0) return;
  const int m = blas_int(C.rows()), n = blas_int(C.cols()), ki = blas_int(k);
  const int lda = blas_int(A.outerStride()), ldb = blas_int(B.outerStride());
  const int ldc = blas_int(C.outerStride());
  dgemm_(transpose ? "T" : "N", "N", &m, &n, &ki, &alpha, A.data(), &lda, B.data(), &ldb, &beta,
         C.data(), &ldc);
}

}  // namespace

Eigen::MatrixXd transpose_times(ConstMatrixRef Q, ConstMatrixRef Y) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(Q.cols(), Y.cols());
  gemm(true, Q, Y, 1, 0, C);
  return C;
}

void subtract_product(ConstMatrixRef Q, ConstMatrixRef C, Eigen::Ref<Eigen::MatrixXd> Y) {
  gemm(false, Q, C, -1, 1, Y);
}

Eigen::MatrixXd times(ConstMatrixRef Q, ConstMatrixRef S) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(Q.rows(), S.cols());
  gemm(false, Q, S, 1, 0, P);
  return P;
}

}  // namespace chladni::cholmod_lanczos
