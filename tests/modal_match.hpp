#pragma once
// Mode comparison for tests: the modal assurance criterion in the mass inner product.
#include <Eigen/Dense>
#include <cmath>

#include "chladni/generalized_problem.hpp"

namespace chladni::test {

/// The MAC two computations of one mode must reach. The canonical basis, the backends and mode
/// tracking achieve 1 − MAC ≤ 4e-15 (measured on December 18, 2026; docs/validation.md), so
/// 1e-9 leaves room for solver tolerances while still failing on any real change of shape (a
/// loose 0.9999 let a rotation of 0.6° within a pair pass).
inline constexpr double kSameShapeMac = 1 - 1e-9;

/// MAC(a, b) = (aᵀMb)² / (aᵀMa · bᵀMb): 1 for the same shape up to scale and sign.
inline double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const SparseMatrix& M) {
  const double ab = a.dot(M * b), aa = a.dot(M * a), bb = b.dot(M * b);
  return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : 0.0;
}

/// The fixed-edge membrane's closed-form mode (p, q) on an n x n lattice, in natural node order:
/// sin(pπi/(n+1)) sin(qπj/(n+1)).
inline Eigen::VectorXd membrane_mode(int n, int p, int q) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(n) * n);
  for (int j = 1; j <= n; ++j)
    for (int i = 1; i <= n; ++i)
      v[(j - 1) * n + (i - 1)] =
          std::sin(p * M_PI * i / (n + 1)) * std::sin(q * M_PI * j / (n + 1));
  return v;
}

}  // namespace chladni::test
