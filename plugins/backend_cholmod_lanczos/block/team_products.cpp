#include "backend_cholmod_lanczos/block/team_products.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "backend_cholmod_lanczos/block/dense_kernels.hpp"

namespace chladni::cholmod_lanczos {
namespace {

/// Below this many rows per thread a helper's wake-up costs more than its share saves.
constexpr Eigen::Index kRowsPerThread = 8192;

/// Thread t's rows [begin, end) out of `threads` near-equal shares of n.
std::pair<Eigen::Index, Eigen::Index> share(Eigen::Index n, int t, int threads) {
  return {n * t / threads, n * (t + 1) / threads};
}

}  // namespace

int TeamProducts::threads_for(Eigen::Index rows) const {
  return static_cast<int>(std::clamp<Eigen::Index>(rows / kRowsPerThread, 1, team_.size()));
}

Eigen::MatrixXd TeamProducts::transpose_times(ConstMatrixRef Q, ConstMatrixRef Y) const {
  const int threads = threads_for(Q.rows());
  if (threads == 1) return cholmod_lanczos::transpose_times(Q, Y);
  std::vector<Eigen::MatrixXd> partial(static_cast<std::size_t>(threads));
  team_.run([&](int t) {
    if (t >= threads) return;
    const auto [begin, end] = share(Q.rows(), t, threads);
    partial[static_cast<std::size_t>(t)] = cholmod_lanczos::transpose_times(
        Q.middleRows(begin, end - begin), Y.middleRows(begin, end - begin));
  });
  Eigen::MatrixXd C = partial.front();
  for (std::size_t t = 1; t < partial.size(); ++t) C += partial[t];
  return C;
}

void TeamProducts::subtract_product(ConstMatrixRef Q, ConstMatrixRef C, Eigen::MatrixXd& Y) const {
  const int threads = threads_for(Q.rows());
  if (threads == 1) return cholmod_lanczos::subtract_product(Q, C, Y);
  team_.run([&](int t) {
    if (t >= threads) return;
    const auto [begin, end] = share(Q.rows(), t, threads);
    cholmod_lanczos::subtract_product(Q.middleRows(begin, end - begin), C,
                                      Y.middleRows(begin, end - begin));
  });
}

Eigen::MatrixXd TeamProducts::times(ConstMatrixRef Q, ConstMatrixRef S) const {
  const int threads = threads_for(Q.rows());
  if (threads == 1) return cholmod_lanczos::times(Q, S);
  Eigen::MatrixXd P(Q.rows(), S.cols());
  team_.run([&](int t) {
    if (t >= threads) return;
    const auto [begin, end] = share(Q.rows(), t, threads);
    P.middleRows(begin, end - begin) = cholmod_lanczos::times(Q.middleRows(begin, end - begin), S);
  });
  return P;
}

}  // namespace chladni::cholmod_lanczos
