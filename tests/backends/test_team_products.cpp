// The block method's row-split BLAS products (team_products.hpp) against Eigen's, for one to
// three threads, strided views of a larger basis, and row counts that split unevenly.
#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "backend_cholmod_lanczos/block/team_products.hpp"

using chladni::cholmod_lanczos::TeamProducts;
using chladni::cholmod_lanczos::WorkerTeam;

TEST_CASE("team products match Eigen's for every thread count") {
  const Eigen::Index n = 3 * 8192 + 777;  // enough rows for three threads, and a ragged split
  const Eigen::MatrixXd basis = Eigen::MatrixXd::Random(n, 12);
  for (int threads : {1, 2, 3}) {
    WorkerTeam team(threads);
    const TeamProducts products(team);
    for (Eigen::Index b : {1, 4, 7}) {
      CAPTURE(threads, b);
      const auto Q = basis.middleCols(2, 9);  // strided, as the Lanczos basis is
      const Eigen::MatrixXd Y = Eigen::MatrixXd::Random(n, b);
      const Eigen::MatrixXd C = products.transpose_times(Q, Y);
      const Eigen::MatrixXd expected = Q.transpose() * Y;
      CHECK((C - expected).norm() <= 1e-12 * expected.norm());
      Eigen::MatrixXd Z = Y;
      products.subtract_product(Q, C, Z);
      CHECK((Z - (Y - Q * C)).norm() <= 1e-12 * Y.norm());
      const Eigen::MatrixXd S = Eigen::MatrixXd::Random(9, b);
      CHECK((products.times(Q, S) - Q * S).norm() <= 1e-12 * (Q * S).norm());
    }
  }
}

TEST_CASE("team products are bit-identical run to run") {
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Random(40001, 9),
                        Y = Eigen::MatrixXd::Random(40001, 4);
  WorkerTeam team(2);
  const TeamProducts products(team);
  CHECK(products.transpose_times(Q, Y) == products.transpose_times(Q, Y));
}
