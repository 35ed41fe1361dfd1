#include "chladni/response_fields.hpp"

#include <cmath>

namespace chladni {

Eigen::VectorXd response_amplitude(const Eigen::VectorXcd& x) { return x.cwiseAbs(); }

Eigen::Vector2d response_shape_weights(const Eigen::VectorXcd& x, const SparseMatrix& M) {
  const Eigen::VectorXd a = x.real(), b = x.imag();
  // ‖a cosθ + b sinθ‖²_M is the quadratic form of G in (cosθ, sinθ): its top eigenvector.
  Eigen::Matrix2d G;
  G(0, 0) = a.dot(M * a);
  G(1, 1) = b.dot(M * b);
  G(0, 1) = G(1, 0) = a.dot(M * b);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(G);
  Eigen::Vector2d c = eig.eigenvectors().col(1);
  const Eigen::VectorXd shape = c[0] * a + c[1] * b;
  if (shape.size() == 0) return c;
  const double largest = shape.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < shape.size(); ++i)
    if (std::fabs(shape[i]) >= largest * (1 - 1e-6)) {
      if (shape[i] < 0) c = -c;
      break;
    }
  return c;
}

Eigen::VectorXd response_shape(const Eigen::VectorXcd& x, const SparseMatrix& M) {
  const Eigen::Vector2d c = response_shape_weights(x, M);
  return c[0] * x.real() + c[1] * x.imag();
}

}  // namespace chladni
