#pragma once
// The block method's tall-skinny BLAS products with their rows split over a worker team, each
// share one single-threaded dgemm. The block iteration runs the BLAS on one thread
// (block_shift_invert.cpp says why), and two row halves on two threads beat OpenBLAS's own two
// threads on these shapes, whose partitioning does not split the long dimension
// (build/bin/chladni_bench_solves times both; docs/performance.md has the figures).
#include <Eigen/Dense>

#include "backend_cholmod_lanczos/factorization/worker_team.hpp"

namespace chladni::cholmod_lanczos {

class TeamProducts {
 public:
  using ConstMatrixRef = Eigen::Ref<const Eigen::MatrixXd>;

  /// Keeps a reference to the team, which must outlive this object.
  explicit TeamProducts(WorkerTeam& team) : team_(team) {}

  /// Qᵀ·Y, the threads' partial products summed in thread order (the same bits every run).
  Eigen::MatrixXd transpose_times(ConstMatrixRef Q, ConstMatrixRef Y) const;
  /// Y −= Q·C.
  void subtract_product(ConstMatrixRef Q, ConstMatrixRef C, Eigen::MatrixXd& Y) const;
  /// Q·S.
  Eigen::MatrixXd times(ConstMatrixRef Q, ConstMatrixRef S) const;

 private:
  /// Threads worth using on `rows` rows: helpers cost a wake-up each.
  int threads_for(Eigen::Index rows) const;

  WorkerTeam& team_;
};

}  // namespace chladni::cholmod_lanczos
