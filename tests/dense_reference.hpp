#pragma once
// Independent references for the completeness tests: the dense backend's full spectrum and
// Sylvester counts from Eigen's dense LDLᵀ, neither of which shares code with the sparse
// backends or the completeness check under test.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "backend_dense/dense_backend.hpp"
#include "chladni/dense_solve.hpp"

namespace chladni::test {

/// Every eigenvalue of the pencil, from the dense backend.
inline Eigen::VectorXd dense_spectrum(const GeneralizedProblem& p) {
  SolverRequest r;
  r.modes = static_cast<int>(p.unknowns());
  return solve_dense(p, r).eigenvalues;
}

/// Eigenvalues of (K, M) below σ, from Eigen's dense LDLᵀ. Eigen's LDLT pivots on the diagonal
/// only and is meant for semidefinite matrices: it resolves σ finely next to stiff springs
/// (test_completeness.cpp) but can miscount K − σM with many negative eigenvalues and several
/// free parts, where symmetric_count serves.
inline long long dense_count(const GeneralizedProblem& p, double sigma) {
  const Eigen::MatrixXd A = Eigen::MatrixXd(p.K) - sigma * Eigen::MatrixXd(p.M);
  return (Eigen::LDLT<Eigen::MatrixXd>(A).vectorD().array() < 0).count();
}

/// Eigenvalues of (K, M) below σ: by Sylvester's law, the negative eigenvalues of the symmetric
/// K − σM, from Eigen's dense symmetric eigensolver (resolution about ε·‖K‖).
inline long long symmetric_count(const GeneralizedProblem& p, double sigma) {
  const Eigen::MatrixXd A = Eigen::MatrixXd(p.K) - sigma * Eigen::MatrixXd(p.M);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  return (eig.eigenvalues().array() < 0).count();
}

/// An eigenvalue of the pencil known to lie within `bound` of `value`.
struct BoundedEigenvalue {
  long double value = 0, bound = 0;
};

/// Every eigenvalue of the pencil as the Rayleigh quotient, summed in long double here, of the
/// dense backend's eigenvector, with its own bound: ρ²/gap (Kato–Temple) from its long-double
/// residual ρ = ‖Kx − θMx‖_{M⁻¹}/‖x‖_M and the gap to the other quotients, or ρ where the gap is
/// not wider than the residuals (a cluster). Dense's values carry an absolute error of ε·λ_max;
/// its vectors' errors enter the quotient squared, so these are far sharper, and where they are
/// not the bound says so. Lumped M only.
inline std::vector<BoundedEigenvalue> rayleigh_reference(const GeneralizedProblem& p) {
  SolverRequest r;
  r.modes = static_cast<int>(p.unknowns());
  const SolverResult dense = solve_dense(p, r);
  const auto n = static_cast<std::size_t>(p.unknowns());
  std::vector<BoundedEigenvalue> out;
  std::vector<long double> rho;
  for (Eigen::Index c = 0; c < dense.vectors.cols(); ++c) {
    const Eigen::VectorXd x = dense.vectors.col(c);
    std::vector<long double> kx(n, 0);
    for (int k = 0; k < p.K.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(p.K, k); it; ++it)
        kx[static_cast<std::size_t>(it.row())] += static_cast<long double>(it.value()) * x[k];
    long double xkx = 0, xmx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      xkx += kx[i] * x[static_cast<Eigen::Index>(i)];
      xmx += static_cast<long double>(x[static_cast<Eigen::Index>(i)]) *
             x[static_cast<Eigen::Index>(i)] *
             p.M.coeff(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
    }
    const long double theta = xkx / xmx;
    long double r2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const long double m = p.M.coeff(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
      const long double res = kx[i] - theta * m * x[static_cast<Eigen::Index>(i)];
      r2 += res * res / m;
    }
    out.push_back({theta, 0});
    rho.push_back(std::sqrt(r2 / xmx));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    long double gap = std::numeric_limits<long double>::infinity();
    for (std::size_t j = 0; j < out.size(); ++j)
      if (j != i) gap = std::min(gap, std::fabs(out[j].value - out[i].value) - rho[j]);
    out[i].bound = gap > rho[i] ? std::min(rho[i], rho[i] * rho[i] / gap) : rho[i];
  }
  std::sort(out.begin(), out.end(), [](const BoundedEigenvalue& a, const BoundedEigenvalue& b) {
    return a.value < b.value;
  });
  return out;
}

/// The unknowns of each connected part of the pencil (breadth-first over K's and M's pattern),
/// written here so that it shares no code with the analysis under test.
inline std::vector<std::vector<Eigen::Index>> pencil_parts(const GeneralizedProblem& p) {
  const Eigen::Index n = p.unknowns();
  std::vector<int> seen(static_cast<std::size_t>(n), 0);
  std::vector<std::vector<Eigen::Index>> parts;
  for (Eigen::Index start = 0; start < n; ++start) {
    if (seen[static_cast<std::size_t>(start)]) continue;
    std::vector<Eigen::Index> part{start};
    seen[static_cast<std::size_t>(start)] = 1;
    for (std::size_t k = 0; k < part.size(); ++k)
      for (const SparseMatrix* A : {&p.K, &p.M})
        for (SparseMatrix::InnerIterator it(*A, part[k]); it; ++it)
          if (!seen[static_cast<std::size_t>(it.row())]) {
            seen[static_cast<std::size_t>(it.row())] = 1;
            part.push_back(it.row());
          }
    parts.push_back(std::move(part));
  }
  return parts;
}

/// Every eigenvalue of the assembled pencil in long double (64-bit significand): for each
/// connected part, the symmetric M^{-1/2} K M^{-1/2} of its lumped M by Eigen's dense solver. A
/// part's error is about 1e-19 times its own largest eigenvalue, so parts of very different
/// scale (a steel ring beside a fabric, masses over 8 decades) do not spoil each other.
inline std::vector<long double> extended_spectrum(const GeneralizedProblem& p) {
  using Wide = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  std::vector<long double> out;
  for (const auto& part : pencil_parts(p)) {
    const auto size = static_cast<Eigen::Index>(part.size());
    Wide a(size, size);
    for (Eigen::Index r = 0; r < size; ++r)
      for (Eigen::Index c = 0; c < size; ++c)
        a(r, c) = p.K.coeff(part[r], part[c]) /
                  std::sqrt(static_cast<long double>(p.M.coeff(part[r], part[r])) *
                            static_cast<long double>(p.M.coeff(part[c], part[c])));
    Eigen::SelfAdjointEigenSolver<Wide> solver(a, Eigen::EigenvaluesOnly);
    for (Eigen::Index i = 0; i < size; ++i) out.push_back(solver.eigenvalues()[i]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace chladni::test
