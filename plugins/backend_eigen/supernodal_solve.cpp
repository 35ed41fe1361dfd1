#include "backend_eigen/supernodal_solve.hpp"

#include <algorithm>
#include <thread>

namespace chladni {
namespace {

using Sweep = void (*)(const SupernodalFactor&, double*, int);

struct Kernels {
  Sweep forward, backward;
};

bool cpu_has_avx2() {
#if defined(CHLADNI_AVX2_KERNELS) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

const Kernels kGeneric{kernels_generic::forward, kernels_generic::backward};

const Kernels& best_kernels() {
#ifdef CHLADNI_AVX2_KERNELS
  static const Kernels chosen =
      cpu_has_avx2() ? Kernels{kernels_avx2::forward, kernels_avx2::backward} : kGeneric;
#else
  static const Kernels chosen = kGeneric;
#endif
  return chosen;
}

}  // namespace

SupernodalSolve::SupernodalSolve(const SupernodalFactor& factor, int threads, bool baseline_kernels)
    : L_(factor),
      threads_(std::max(1, threads)),
      baseline_(baseline_kernels),
      workspace_(static_cast<std::size_t>(threads_)) {}

bool SupernodalSolve::uses_avx2() { return best_kernels().forward != kGeneric.forward; }

/// Permutes a chunk of columns into the row-major workspace, sweeps L and Lᵀ, and permutes back.
void SupernodalSolve::solve_columns(const double* X, double* Y, Eigen::Index first,
                                    Eigen::Index count, std::vector<double>& z) const {
  const std::size_t n = static_cast<std::size_t>(L_.n);
  for (Eigen::Index done = 0; done < count; done += kMaxKernelWidth) {
    const int width = static_cast<int>(std::min<Eigen::Index>(kMaxKernelWidth, count - done));
    const std::size_t column = static_cast<std::size_t>(first + done);
    z.resize(n * static_cast<std::size_t>(width));
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < width; ++c)
        z[i * width + c] = X[(column + c) * n + static_cast<std::size_t>(L_.perm[i])];
    const Kernels& k = baseline_ ? kGeneric : best_kernels();
    k.forward(L_, z.data(), width);
    k.backward(L_, z.data(), width);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < width; ++c)
        Y[(column + c) * n + static_cast<std::size_t>(L_.perm[i])] = z[i * width + c];
  }
}

void SupernodalSolve::solve(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
  const Eigen::Index b = X.cols();
  Y.resize(X.rows(), b);
  // Each thread takes a contiguous share of the columns; one pass over the factor per chunk of
  // up to kMaxKernelWidth columns, so shares are rounded to whole chunks when there are enough.
  const Eigen::Index threads = std::min<Eigen::Index>(threads_, b);
  std::vector<std::thread> helpers;
  Eigen::Index first = 0;
  for (Eigen::Index t = 0; t < threads; ++t) {
    const Eigen::Index count = (b - first) / (threads - t);
    if (t + 1 < threads)
      helpers.emplace_back([&, first, count, t] {
        solve_columns(X.data(), Y.data(), first, count, workspace_[static_cast<std::size_t>(t)]);
      });
    else
      solve_columns(X.data(), Y.data(), first, count, workspace_[static_cast<std::size_t>(t)]);
    first += count;
  }
  for (std::thread& h : helpers) h.join();
}

void SupernodalSolve::solve(const double* x, double* y) {
  solve_columns(x, y, 0, 1, workspace_.front());
}

}  // namespace chladni
