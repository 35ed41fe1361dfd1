// Candidates for the factorization of K − σM at a shift inside the spectrum (issue 28: spectrum
// slicing), on the 5-point fixed-edge membrane with unit masses (the seed's type 0), whose
// eigenvalues have the closed form 4 − 2cos(iπ/(n+1)) − 2cos(jπ/(n+1)).
//
// For shifts halfway between the closed form's eigenvalues k and k + 1 (the end of a cluster), each
// candidate is timed (analysis, numeric factorization, a solve of a 4-column block) and checked:
// its inertia against k, and the backward error ‖A·X − B‖_F / (‖A‖₁·‖X‖_F) of the solve. As the
// reference the supernodal LLᵀ below the spectrum, which the backend's first slice uses.
//
// usage: build/bin/chladni_bench_indefinite [n ...]     (default: 150 300 600)
#include <cholmod.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "chladni/blas_threads.hpp"

namespace {

using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

Sparse membrane(int n, double sigma) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      t.emplace_back(k, k, 4.0 - sigma);
      if (i + 1 < n) t.emplace_back(k + 1, k, -1.0);
      if (j + 1 < n) t.emplace_back(k + n, k, -1.0);
    }
  Sparse A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

std::vector<double> closed_form(int n) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n) * n);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j)
      v.push_back(4 - 2 * std::cos(i * M_PI / (n + 1)) - 2 * std::cos(j * M_PI / (n + 1)));
  std::sort(v.begin(), v.end());
  return v;
}

class OpenLDLT : public Eigen::CholmodSimplicialLDLT<Sparse, Eigen::Lower> {
 public:
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};

long long negative_pivots(const cholmod_factor* L, double& smallest) {
  const auto* p = static_cast<const int*>(L->p);
  const auto* x = static_cast<const double*>(L->x);
  long long below = 0;
  smallest = INFINITY;
  for (std::size_t j = 0; j < L->n; ++j) {
    below += x[p[j]] < 0;
    smallest = std::min(smallest, std::fabs(x[p[j]]));
  }
  return below;
}

double backward_error(const Sparse& lower, const Eigen::MatrixXd& X, const Eigen::MatrixXd& B) {
  const Sparse full = Sparse(lower.selfadjointView<Eigen::Lower>());
  double norm1 = 0;
  for (int k = 0; k < full.outerSize(); ++k) {
    double s = 0;
    for (Sparse::InnerIterator it(full, k); it; ++it) s += std::fabs(it.value());
    norm1 = std::max(norm1, s);
  }
  return (full * X - B).norm() / (norm1 * X.norm());
}

void bench_ldlt(int n, const std::vector<double>& lambda, long long k) {
  const double sigma = 0.5 * (lambda[k - 1] + lambda[k]);
  const double gap = (lambda[k] - lambda[k - 1]) / lambda[k];
  const Sparse A = membrane(n, sigma);
  OpenLDLT ldlt;
  auto t = Clock::now();
  ldlt.analyzePattern(A);
  const double analyse = since(t);
  t = Clock::now();
  ldlt.factorize(A);
  const double factor = since(t);
  double smallest = 0;
  const long long count = negative_pivots(ldlt.factor(), smallest);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 4);
  t = Clock::now();
  const Eigen::MatrixXd X = ldlt.solve(B);
  const double solve = since(t);
  std::printf(
      "  LDLT  k=%6lld gap %.1e: analyse %.3f s, factor %.3f s, solve(4) %.4f s, "
      "inertia %lld (%s), min|d| %.1e, backward error %.1e\n",
      k, gap, analyse, factor, solve, count, count == k ? "exact" : "WRONG", smallest,
      backward_error(A, X, B));
}

void bench_llt(int n) {
  const Sparse A = membrane(n, -1e-7 * 4);
  Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> llt;
  auto t = Clock::now();
  llt.analyzePattern(A);
  const double analyse = since(t);
  t = Clock::now();
  llt.factorize(A);
  const double factor = since(t);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 4);
  t = Clock::now();
  const Eigen::MatrixXd X = llt.solve(B);
  const double solve = since(t);
  std::printf(
      "  supernodal LLT below the spectrum: analyse %.3f s, factor %.3f s, solve(4) "
      "%.4f s, nnz(L) %.3g, backward error %.1e\n",
      analyse, factor, solve, llt.cholmod().lnz, backward_error(A, X, B));
}

/// The end of the cluster holding eigenvalue `k` (1-based), so that σ lies in a gap.
long long cluster_end(const std::vector<double>& lambda, long long k) {
  while (k < static_cast<long long>(lambda.size()) &&
         lambda[k] - lambda[k - 1] <= 1e-12 * lambda[k])
    ++k;
  return k;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {150, 300, 600};
  const chladni::ScopedBlasThreads one_thread(1);
  for (int n : sizes) {
    const std::vector<double> lambda = closed_form(n);
    const long long size = static_cast<long long>(lambda.size());
    std::printf("membrane %d x %d (%lld unknowns)\n", n, n, size);
    bench_llt(n);
    for (long long k : {100LL, 1000LL, 8921LL, size / 2, size - 100})
      if (k < size) bench_ldlt(n, lambda, cluster_end(lambda, k));
  }
}
