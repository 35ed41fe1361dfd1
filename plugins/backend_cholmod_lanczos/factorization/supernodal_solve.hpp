#pragma once
// (LLᵀ)⁻¹ applied to a block of right-hand sides on a CHOLMOD supernodal factor, with the
// elimination tree's subtrees spread over threads (supernodal_schedule.hpp). Faster than
// CHOLMOD's own solve on a lattice's factor, most of all on a few columns (supernodal_kernels.inc
// says why; build/bin/chladni_bench_solves times both, docs/performance.md has the figures).
#include <Eigen/Dense>
#include <vector>

#include "backend_cholmod_lanczos/factorization/supernodal_factor.hpp"
#include "backend_cholmod_lanczos/factorization/supernodal_schedule.hpp"
#include "backend_cholmod_lanczos/factorization/worker_team.hpp"

namespace chladni::cholmod_lanczos {

class SupernodalSolve {
 public:
  /// The arrays `factor` points to must outlive this object. `threads` ≥ 1 caps the threads of a
  /// solve. `baseline_kernels` forces the kernels built for baseline x86-64 (for tests).
  SupernodalSolve(const SupernodalFactor& factor, int threads, bool baseline_kernels = false);

  /// Y = A⁻¹X for A = P·L·Lᵀ·Pᵀ. Not for concurrent use: the workspaces are the object's.
  void solve(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y);
  /// y = A⁻¹x for one vector of length n.
  void solve(const double* x, double* y);

  /// Whether this CPU runs the AVX2 + FMA kernels.
  static bool uses_avx2();
  /// The schedule's estimated parallel time over the serial one.
  double estimated_ratio() const { return schedule_.estimated_ratio(); }

 private:
  /// Solves columns [first, first + count) of X into Y, count ≤ kMaxKernelWidth.
  void solve_chunk(const double* X, double* Y, std::size_t first, int count);
  void forward(int width);
  void backward(int width);

  SupernodalFactor L_;
  SupernodalSchedule schedule_;
  WorkerTeam team_;  // one member per thread of the schedule
  bool baseline_;
  std::vector<double> z_;  // (n + private top rows) x width, row-major
};

}  // namespace chladni::cholmod_lanczos
