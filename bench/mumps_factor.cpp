// MUMPS (sequential, Debian's libmumps-seq) as the other candidate for the factorization of
// K − σM at shifts inside the spectrum (issue 28), on the same 5-point fixed membrane and the same
// shifts as chladni_bench_indefinite: a symmetric indefinite LDLᵀ with pivoting (SYM = 2) whose
// inertia is INFOG(12), the number of negative pivots (ICNTL(13) = 1 keeps the root node
// sequential so that the count is exact). Timed: analysis, factorization and a 4-column solve;
// checked: the inertia against the closed form and the backward error of the solve.
//
// usage: build/bin/chladni_bench_mumps [n ...]     (default: 150 300)
#include <dmumps_c.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::vector<double> closed_form(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j)
      v.push_back(4 - 2 * std::cos(i * M_PI / (n + 1)) - 2 * std::cos(j * M_PI / (n + 1)));
  std::sort(v.begin(), v.end());
  return v;
}

struct Triangle {  // the lower triangle of K − σM, 1-based coordinates as MUMPS reads them
  std::vector<int> row, col;
  std::vector<double> value;
};

Triangle membrane(int n, double sigma) {
  Triangle t;
  auto add = [&](int r, int c, double v) {
    t.row.push_back(r + 1), t.col.push_back(c + 1), t.value.push_back(v);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      add(k, k, 4.0 - sigma);
      if (i + 1 < n) add(k + 1, k, -1.0);
      if (j + 1 < n) add(k + n, k, -1.0);
    }
  return t;
}

/// ‖A·X − B‖_F / (‖A‖₁·‖X‖_F) with A from its lower triangle (‖A‖₁ ≤ 8 here: 4 + 4·1).
double backward_error(const Triangle& t, int size, const Eigen::MatrixXd& X,
                      const Eigen::MatrixXd& B) {
  Eigen::MatrixXd AX = Eigen::MatrixXd::Zero(size, X.cols());
  for (std::size_t e = 0; e < t.value.size(); ++e) {
    const int r = t.row[e] - 1, c = t.col[e] - 1;
    AX.row(r) += t.value[e] * X.row(c);
    if (r != c) AX.row(c) += t.value[e] * X.row(r);
  }
  double norm1 = 0;
  Eigen::VectorXd colsum = Eigen::VectorXd::Zero(size);
  for (std::size_t e = 0; e < t.value.size(); ++e) {
    colsum[t.col[e] - 1] += std::fabs(t.value[e]);
    if (t.row[e] != t.col[e]) colsum[t.row[e] - 1] += std::fabs(t.value[e]);
  }
  norm1 = colsum.maxCoeff();
  return (AX - B).norm() / (norm1 * X.norm());
}

void bench(int n, const std::vector<double>& lambda, long long k) {
  const double sigma = 0.5 * (lambda[k - 1] + lambda[k]);
  Triangle t = membrane(n, sigma);
  const int size = n * n;
  DMUMPS_STRUC_C id{};
  id.comm_fortran = -987654;  // MPI_COMM_WORLD's stand-in in the sequential library
  id.par = 1;
  id.sym = 2;  // symmetric indefinite
  id.job = -1;
  dmumps_c(&id);
  id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;  // no output
  id.icntl[3] = 0;
  id.icntl[12] = 1;   // ICNTL(13): exact inertia
  id.icntl[23] = 1;   // ICNTL(24): null pivot detection
  id.icntl[13] = 60;  // ICNTL(14): room for delayed pivots (the default 20 % failed, INFOG(1) = -9)
  id.n = size;
  id.nnz = static_cast<MUMPS_INT8>(t.value.size());
  id.irn = t.row.data();
  id.jcn = t.col.data();
  id.a = t.value.data();
  auto start = Clock::now();
  id.job = 1;
  dmumps_c(&id);
  const double analyse = since(start);
  start = Clock::now();
  id.job = 2;
  dmumps_c(&id);
  const double factor = since(start);
  const int factor_status = id.infog[0];
  const long long count = id.infog[11];  // INFOG(12)
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(size, 4);
  Eigen::MatrixXd X = B;
  id.nrhs = 4;
  id.lrhs = size;
  id.rhs = X.data();
  start = Clock::now();
  id.job = 3;
  dmumps_c(&id);
  const double solve = since(start);
  std::printf(
      "  MUMPS k=%6lld: analyse %.3f s, factor %.3f s, solve(4) %.4f s, inertia %lld (%s), "
      "entries of the factor %.3g, backward error %.1e, INFOG(1) %d\n",
      k, analyse, factor, solve, count, count == k ? "exact" : "WRONG",
      static_cast<double>(id.infog[28]), backward_error(t, size, X, B), factor_status);
  id.job = -2;
  dmumps_c(&id);
}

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
  if (sizes.empty()) sizes = {150, 300};
  for (int n : sizes) {
    const std::vector<double> lambda = closed_form(n);
    const long long size = static_cast<long long>(lambda.size());
    std::printf("membrane %d x %d (%lld unknowns)\n", n, n, size);
    for (long long k : {100LL, 1000LL, 8921LL, size / 2, size - 100})
      if (k < size) bench(n, lambda, cluster_end(lambda, k));
  }
}
