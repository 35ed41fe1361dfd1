#include "backend_cholmod_lanczos/factorization/supernodal_solve.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "backend_cholmod_lanczos/factorization/cpu_features.hpp"

namespace chladni::cholmod_lanczos {
namespace {

using Sweep = void (*)(const SupernodalFactor&, double*, int, SupernodeList);

struct Kernels {
  Sweep forward, backward;
};

const Kernels kGeneric{kernels_generic::forward, kernels_generic::backward};

const Kernels& best_kernels() {
#ifdef CHLADNI_AVX2_KERNELS
  static const Kernels avx2{kernels_avx2::forward, kernels_avx2::backward};
  if (use_avx2_kernels()) return avx2;
#endif
  return kGeneric;
}

}  // namespace

SupernodalSolve::SupernodalSolve(const SupernodalFactor& factor, int threads, bool baseline_kernels)
    : L_(factor),
      schedule_(factor, std::max(1, threads)),
      team_(schedule_.threads()),
      baseline_(baseline_kernels) {}

bool SupernodalSolve::uses_avx2() { return best_kernels().forward != kGeneric.forward; }

/// The threads sweep their subtrees, writing top rows into their private rows, which are then
/// added in; then the top is swept alone.
void SupernodalSolve::forward(int width) {
  const Kernels& k = baseline_ ? kGeneric : best_kernels();
  const int threads = schedule_.threads();
  if (threads > 1) {
    const std::size_t n = static_cast<std::size_t>(L_.n), w = static_cast<std::size_t>(width);
    const std::vector<int>& columns = schedule_.top_columns();
    std::fill(z_.begin() + static_cast<std::ptrdiff_t>(n * w), z_.end(), 0.0);
    team_.run(
        [&](int t) { k.forward(schedule_.redirected(), z_.data(), width, schedule_.own(t)); });
    for (int t = 0; t < threads; ++t) {
      const double* mine = z_.data() + (n + static_cast<std::size_t>(t) * columns.size()) * w;
      for (std::size_t i = 0; i < columns.size(); ++i)
        for (std::size_t c = 0; c < w; ++c)
          z_[static_cast<std::size_t>(columns[i]) * w + c] += mine[i * w + c];
    }
  }
  k.forward(L_, z_.data(), width, schedule_.top());
}

/// The top first, alone; then the threads' subtrees, which only read the top's rows.
void SupernodalSolve::backward(int width) {
  const Kernels& k = baseline_ ? kGeneric : best_kernels();
  k.backward(L_, z_.data(), width, schedule_.top());
  if (schedule_.threads() > 1)
    team_.run([&](int t) { k.backward(L_, z_.data(), width, schedule_.own(t)); });
}

/// Permutes a chunk of columns into the row-major workspace, sweeps L and Lᵀ, and permutes back.
/// The permutations read or write scattered rows, latency-bound and a sizeable part of a solve
/// on one thread (docs/performance.md), so they are split over the threads too.
void SupernodalSolve::solve_chunk(const double* X, double* Y, std::size_t first, int count) {
  const std::size_t n = static_cast<std::size_t>(L_.n), w = static_cast<std::size_t>(count);
  const int threads = schedule_.threads();
  const std::size_t rows =
      n + static_cast<std::size_t>(threads > 1 ? threads : 0) * schedule_.top_columns().size();
  z_.resize(rows * w);
  const int* perm = L_.perm;
  const auto share = [&](int t) {
    return std::pair{n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads),
                     n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads)};
  };
  team_.run([&](int t) {
    const auto [begin, end] = share(t);
    for (std::size_t i = begin; i < end; ++i)
      for (std::size_t c = 0; c < w; ++c)
        z_[i * w + c] = X[(first + c) * n + static_cast<std::size_t>(perm[i])];
  });
  forward(count);
  backward(count);
  team_.run([&](int t) {
    const auto [begin, end] = share(t);
    for (std::size_t i = begin; i < end; ++i)
      for (std::size_t c = 0; c < w; ++c)
        Y[(first + c) * n + static_cast<std::size_t>(perm[i])] = z_[i * w + c];
  });
}

void SupernodalSolve::solve(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
  if (X.rows() != L_.n)
    throw std::invalid_argument("supernodal solve: right-hand sides of the wrong length");
  Y.resize(X.rows(), X.cols());
  for (Eigen::Index done = 0; done < X.cols(); done += kMaxKernelWidth)
    solve_chunk(X.data(), Y.data(), static_cast<std::size_t>(done),
                static_cast<int>(std::min<Eigen::Index>(kMaxKernelWidth, X.cols() - done)));
}

void SupernodalSolve::solve(const double* x, double* y) { solve_chunk(x, y, 0, 1); }

}  // namespace chladni::cholmod_lanczos
