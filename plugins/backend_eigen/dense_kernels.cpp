#include "backend_eigen/dense_kernels.hpp"

#include <limits>
#include <stdexcept>

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace chladni {
namespace {

int blas_int(Eigen::Index v) {
  if (v > std::numeric_limits<int>::max()) throw std::length_error("matrix too large for BLAS");
  return static_cast<int>(v);
}

}  // namespace

Eigen::MatrixXd transpose_times(ConstMatrixRef Q, ConstMatrixRef Y) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(Q.cols(), Y.cols());
  if (Q.cols() == 0 || Y.cols() == 0 || Q.rows() == 0) return C;
  const int m = blas_int(Q.cols()), n = blas_int(Y.cols()), k = blas_int(Q.rows());
  const int lda = blas_int(Q.outerStride()), ldb = blas_int(Y.outerStride());
  const double one = 1, zero = 0;
  dgemm_("T", "N", &m, &n, &k, &one, Q.data(), &lda, Y.data(), &ldb, &zero, C.data(), &m);
  return C;
}

void subtract_product(ConstMatrixRef Q, ConstMatrixRef C, Eigen::MatrixXd& Y) {
  if (Q.cols() == 0 || Y.cols() == 0 || Q.rows() == 0) return;
  const int m = blas_int(Q.rows()), n = blas_int(Y.cols()), k = blas_int(Q.cols());
  const int lda = blas_int(Q.outerStride()), ldb = blas_int(C.outerStride()), ldc = m;
  const double one = 1, minus_one = -1;
  dgemm_("N", "N", &m, &n, &k, &minus_one, Q.data(), &lda, C.data(), &ldb, &one, Y.data(), &ldc);
}

Eigen::MatrixXd times(ConstMatrixRef Q, ConstMatrixRef S) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(Q.rows(), S.cols());
  if (Q.rows() == 0 || S.cols() == 0 || Q.cols() == 0) return P;
  const int m = blas_int(Q.rows()), n = blas_int(S.cols()), k = blas_int(Q.cols());
  const int lda = blas_int(Q.outerStride()), ldb = blas_int(S.outerStride());
  const double one = 1, zero = 0;
  dgemm_("N", "N", &m, &n, &k, &one, Q.data(), &lda, S.data(), &ldb, &zero, P.data(), &m);
  return P;
}

}  // namespace chladni
