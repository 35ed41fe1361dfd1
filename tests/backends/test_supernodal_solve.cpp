// The eigen backend's own block triangular solves on a CHOLMOD supernodal factor
// (supernodal_solve.hpp), against CHOLMOD's solve and the residual ‖A·Y − X‖, for every block
// width the kernels take, leftover chunks, and one to three threads.
#include <cholmod.h>

#include <Eigen/Sparse>
#include <catch2/catch.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "backend_cholmod_lanczos/factorization/cholmod_view.hpp"
#include "backend_cholmod_lanczos/factorization/supernodal_solve.hpp"

namespace {

using namespace chladni;
using namespace chladni::cholmod_lanczos;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// 5-point Laplacian on nx x ny plus `links` random long-range springs, which make supernodes
/// of uneven widths (columns left over from the kernels' groups of four) and far rows.
Sparse test_matrix(int nx, int ny, int links, unsigned seed) {
  std::vector<Eigen::Triplet<double>> t;
  const int n = nx * ny;
  auto spring = [&](int a, int b, double k) {
    t.emplace_back(a, a, k), t.emplace_back(b, b, k);
    t.emplace_back(a, b, -k), t.emplace_back(b, a, -k);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = j * nx + i;
      t.emplace_back(k, k, 0.1);  // ground springs: positive definite
      if (i + 1 < nx) spring(k, k + 1, 1.0);
      if (j + 1 < ny) spring(k, k + nx, 1.0);
    }
  std::mt19937 engine(seed);
  std::uniform_int_distribution<int> node(0, n - 1);
  for (int l = 0; l < links; ++l) {
    const int a = node(engine), b = node(engine);
    if (a != b) spring(a, b, 0.5);
  }
  Sparse A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

/// CHOLMOD's supernodal factor of A, and our view of it.
struct Factor {
  cholmod_common common;
  cholmod_factor* L = nullptr;
  Sparse lower;

  explicit Factor(const Sparse& A) : lower(A.triangularView<Eigen::Lower>()) {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    cholmod_sparse S = view(lower);
    L = cholmod_analyze(&S, &common);
    cholmod_factorize(&S, L, &common);
    REQUIRE(common.status == CHOLMOD_OK);
    REQUIRE(L->minor == L->n);  // positive definite: the whole factor was formed
  }
  ~Factor() {
    cholmod_free_factor(&L, &common);
    cholmod_finish(&common);
  }
  static cholmod_sparse view(Sparse& A) {
    cholmod_sparse S{};
    S.nrow = S.ncol = static_cast<std::size_t>(A.rows());
    S.nzmax = static_cast<std::size_t>(A.nonZeros());
    S.p = A.outerIndexPtr(), S.i = A.innerIndexPtr(), S.x = A.valuePtr();
    S.stype = -1, S.itype = CHOLMOD_INT, S.xtype = CHOLMOD_REAL, S.dtype = CHOLMOD_DOUBLE;
    S.sorted = 1, S.packed = 1;
    return S;
  }
  SupernodalFactor supernodal() const { return supernodal_view(L).value(); }
  Eigen::MatrixXd cholmod_solve(const Eigen::MatrixXd& X) {
    cholmod_dense B{};
    B.nrow = static_cast<std::size_t>(X.rows()), B.ncol = static_cast<std::size_t>(X.cols());
    B.nzmax = B.nrow * B.ncol, B.d = B.nrow;
    B.x = const_cast<double*>(X.data()), B.xtype = CHOLMOD_REAL, B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* Y = ::cholmod_solve(CHOLMOD_A, L, &B, &common);
    Eigen::MatrixXd out =
        Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(Y->x), X.rows(), X.cols());
    cholmod_free_dense(&Y, &common);
    return out;
  }
};

}  // namespace

TEST_CASE("supernodal block solves match CHOLMOD's for every width and thread count") {
  const Sparse A = test_matrix(37, 41, 60, 7);
  Factor factor(A);
  REQUIRE(factor.L->is_super);
  if (!SupernodalSolve::uses_avx2())
    WARN("this CPU or build has no AVX2 kernels: both passes below run the baseline ones");
  const SupernodalFactor f = factor.supernodal();
  const Sparse full = A;  // both triangles
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (const bool baseline : {false, true})
    for (int threads : {1, 2, 3}) {
      SupernodalSolve solver(f, threads, baseline);
      for (int width : {1, 2, 3, 4, 5, 7, 8, 9, 13, 16, 19}) {
        CAPTURE(baseline, threads, width, SupernodalSolve::uses_avx2());
        Eigen::MatrixXd X(A.rows(), width);
        for (Eigen::Index k = 0; k < X.size(); ++k) X.data()[k] = uniform(engine);
        Eigen::MatrixXd Y;
        solver.solve(X, Y);
        CHECK((full * Y - X).norm() / X.norm() < 1e-12);
        const Eigen::MatrixXd reference = factor.cholmod_solve(X);
        CHECK((Y - reference).norm() / reference.norm() < 1e-12);
      }
    }
}

TEST_CASE("the single-vector supernodal solve agrees with the block one") {
  const Sparse A = test_matrix(60, 25, 0, 1);
  Factor factor(A);
  SupernodalSolve solver(factor.supernodal(), 2);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.rows(), -1, 2);
  Eigen::VectorXd y(A.rows());
  solver.solve(x.data(), y.data());
  const Sparse full = A;
  CHECK((full * y - x).norm() / x.norm() < 1e-12);
  Eigen::MatrixXd Y;
  solver.solve(Eigen::MatrixXd(x), Y);
  CHECK((Y.col(0) - y).norm() <= 1e-14 * y.norm());
}

/// Two lattices side by side with no coupling: the elimination tree is a forest.
Sparse two_sheets(int nx, int ny) {
  const Sparse a = test_matrix(nx, ny, 0, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int copy = 0; copy < 2; ++copy)
    for (int k = 0; k < a.outerSize(); ++k)
      for (Sparse::InnerIterator it(a, k); it; ++it)
        t.emplace_back(it.row() + copy * a.rows(), it.col() + copy * a.rows(), it.value());
  Sparse A(2 * a.rows(), 2 * a.rows());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST_CASE("supernodal solves on a forest split its trees over threads") {
  const Sparse A = two_sheets(60, 50);
  Factor factor(A);
  SupernodalSolve serial(factor.supernodal(), 1), parallel(factor.supernodal(), 2);
  CHECK(parallel.estimated_ratio() < 0.8);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(A.rows(), 5);
  Eigen::MatrixXd Y1, Y2;
  serial.solve(X, Y1);
  parallel.solve(X, Y2);
  const Sparse full = A;
  CHECK((full * Y2 - X).norm() / X.norm() < 1e-12);
  CHECK((Y2 - Y1).norm() <= 1e-13 * Y1.norm());
}

TEST_CASE("supernodal solves check the right-hand sides' length") {
  const Sparse A = test_matrix(20, 20, 0, 1);
  Factor factor(A);
  SupernodalSolve solver(factor.supernodal(), 1);
  Eigen::MatrixXd Y;
  CHECK_THROWS_AS(solver.solve(Eigen::MatrixXd::Ones(A.rows() + 1, 2), Y), std::invalid_argument);
}

TEST_CASE("supernodal solves split the elimination tree over threads") {
  for (const int links : {0, 60}) {
    const Sparse A = test_matrix(80, 70, links, 5);
    Factor factor(A);
    const SupernodalFactor f = factor.supernodal();
    SupernodalSolve serial(f, 1), parallel(f, 2), wider(f, 3);
    CAPTURE(links, parallel.estimated_ratio(), wider.estimated_ratio());
    CHECK(serial.estimated_ratio() == 1);
    CHECK(parallel.estimated_ratio() < 0.8);  // a lattice's tree splits well
    CHECK(wider.estimated_ratio() < parallel.estimated_ratio());
    std::mt19937_64 engine(11);
    std::uniform_real_distribution<double> uniform(-1, 1);
    Eigen::MatrixXd X(A.rows(), 6);
    for (Eigen::Index k = 0; k < X.size(); ++k) X.data()[k] = uniform(engine);
    Eigen::MatrixXd Y1, Y2, Y3;
    serial.solve(X, Y1);
    parallel.solve(X, Y2);
    wider.solve(X, Y3);
    const Sparse full = A;
    CHECK((full * Y2 - X).norm() / X.norm() < 1e-12);
    CHECK((Y2 - Y1).norm() <= 1e-13 * Y1.norm());
    CHECK((Y3 - Y1).norm() <= 1e-13 * Y1.norm());
  }
}
