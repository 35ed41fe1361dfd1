// The cholmod_lanczos backend's block triangular solves against CHOLMOD's own, on the factor of the
// 5-point fixed-edge membrane (the seed's type 0, K − σM with unit masses), per right-hand side,
// for block widths 1, 2, 4, 8 and 16 and one or two threads. Every result is checked by its
// residual ‖A·Y − X‖/‖X‖.
//
// Then the block Gram–Schmidt's two basis products, C = QᵀY and Y −= Q·C (10⁶ x 60 basis, 4
// columns), through OpenBLAS on two threads and through the backend's row split over a worker
// team of two single-threaded dgemm calls (block/team_products.hpp).
//
// usage: build/bin/chladni_bench_solves [n ...]     (default: 150 1000; n x n lattice)
#include <cholmod.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "backend_cholmod_lanczos/block/dense_kernels.hpp"
#include "backend_cholmod_lanczos/block/team_products.hpp"
#include "backend_cholmod_lanczos/factorization/cholmod_view.hpp"
#include "backend_cholmod_lanczos/factorization/supernodal_solve.hpp"
#include "chladni/blas_threads.hpp"

namespace {

namespace backend = chladni::cholmod_lanczos;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Clock = std::chrono::steady_clock;

Sparse membrane(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      t.emplace_back(k, k, 4.0);
      if (i + 1 < n) t.emplace_back(k + 1, k, -1.0);
      if (j + 1 < n) t.emplace_back(k + n, k, -1.0);
    }
  Sparse A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

class OpenLLT : public Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> {
 public:
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};

/// Milliseconds per right-hand side of `solve`, repeated until ~0.5 s have passed.
template <class Solve>
double per_vector_ms(const Sparse& full, int width, Solve solve, double& residual) {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(full.rows(), width);
  Eigen::MatrixXd Y;
  int runs = 0;
  const auto start = Clock::now();
  double seconds = 0;
  while (seconds < 0.5 || runs < 2) {
    solve(X, Y);
    ++runs;
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
  residual = (full * Y - X).norm() / X.norm();
  return 1e3 * seconds / runs / width;
}

void bench(int n) {
  const Sparse lower = membrane(n);
  const Sparse full = Sparse(lower.selfadjointView<Eigen::Lower>());
  OpenLLT cholmod;
  const auto t0 = Clock::now();
  cholmod.compute(full);
  const double factor_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("membrane %d x %d: %d unknowns, factor %.2f s, nnz(L) %.3g, stored %zu\n", n, n,
              n * n, factor_s, cholmod.cholmod().lnz, cholmod.factor()->xsize);
  std::printf("%6s %14s %14s %14s   (ms per right-hand side; residuals below 1e-12)\n", "width",
              "CHOLMOD", "ours 1 thread", "ours 2 threads");
  const backend::SupernodalFactor f = backend::supernodal_view(cholmod.factor()).value();
  backend::SupernodalSolve one(f, 1), two(f, 2);
  for (int width : {1, 2, 4, 8, 16}) {
    double r1 = 0, r2 = 0, r3 = 0;
    const double a = per_vector_ms(
        full, width, [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) { Y = cholmod.solve(X); },
        r1);
    const double b = per_vector_ms(
        full, width, [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) { one.solve(X, Y); }, r2);
    const double c = per_vector_ms(
        full, width, [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) { two.solve(X, Y); }, r3);
    const bool ok = r1 < 1e-12 && r2 < 1e-12 && r3 < 1e-12;
    std::printf("%6d %14.3f %14.3f %14.3f%s\n", width, a, b, c, ok ? "" : "   RESIDUAL TOO LARGE");
  }
  std::printf("two-thread schedule: estimated %.2f of the serial time; AVX2 kernels: %s\n\n",
              two.estimated_ratio(), backend::SupernodalSolve::uses_avx2() ? "yes" : "no");
}

/// Milliseconds per call of f, repeated until ~0.5 s have passed.
template <class F>
double per_call_ms(F f) {
  int runs = 0;
  const auto start = Clock::now();
  double seconds = 0;
  while (seconds < 0.5 || runs < 2) {
    f();
    ++runs;
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return 1e3 * seconds / runs;
}

void bench_products() {
  const Eigen::Index n = 1000000, k = 60, b = 4;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Random(n, k);
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(n, b);
  const Eigen::MatrixXd C = 1e-9 * Eigen::MatrixXd::Random(k, b);
  const int previous = chladni::set_blas_threads(2);
  const double gram_blas = per_call_ms([&] { backend::transpose_times(Q, Y); });
  const double sub_blas = per_call_ms([&] { backend::subtract_product(Q, C, Y); });
  chladni::set_blas_threads(1);
  backend::WorkerTeam team(2);
  const backend::TeamProducts products(team);
  const double gram_team = per_call_ms([&] { products.transpose_times(Q, Y); });
  const double sub_team = per_call_ms([&] { products.subtract_product(Q, C, Y); });
  if (previous > 0) chladni::set_blas_threads(previous);
  std::printf("basis products, 10⁶ x 60 basis, 4 columns (ms per call):\n");
  std::printf("  QᵀY     OpenBLAS 2 threads %7.2f   team of 2 x 1-thread dgemm %7.2f\n", gram_blas,
              gram_team);
  std::printf("  Y −= QC OpenBLAS 2 threads %7.2f   team of 2 x 1-thread dgemm %7.2f\n", sub_blas,
              sub_team);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {150, 1000};
  for (int n : sizes) bench(n);
  bench_products();
}
