#pragma once
// (LLᵀ)⁻¹ applied to a block of right-hand sides on a CHOLMOD supernodal factor, with the
// columns spread over threads: at 10⁶ unknowns a solve with 8 right-hand sides costs 30 ms per
// vector on two threads against 51 ms for CHOLMOD's own (supernodal_kernels.inc says why).
#include <Eigen/Dense>
#include <vector>

#include "backend_eigen/supernodal_factor.hpp"

namespace chladni {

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

 private:
  /// Solves columns [first, first + count) of X into Y with workspace `z`, in chunks the
  /// kernels take.
  void solve_columns(const double* X, double* Y, Eigen::Index first, Eigen::Index count,
                     std::vector<double>& z) const;

  SupernodalFactor L_;
  int threads_;
  bool baseline_;
  std::vector<std::vector<double>> workspace_;  // one per thread: n x width, row-major
};

}  // namespace chladni
