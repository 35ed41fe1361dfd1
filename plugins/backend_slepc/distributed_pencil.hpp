#pragma once
// K and M as PETSc parallel AIJ matrices, each process holding its block of rows. Built from
// this process's rows of the assembled pencil (the other rows may be empty: see
// SolverBackend::owned_rows).
#include <petscmat.h>

#include <utility>

#include "chladni/generalized_problem.hpp"

namespace chladni {

class DistributedPencil {
 public:
  DistributedPencil(const GeneralizedProblem& problem, std::pair<long long, long long> rows,
                    MPI_Comm comm);
  ~DistributedPencil();
  DistributedPencil(const DistributedPencil&) = delete;
  DistributedPencil& operator=(const DistributedPencil&) = delete;

  Mat K() const { return K_; }
  Mat M() const { return M_; }
  /// ‖K‖₁ and ‖M‖₁ of the whole matrices (collective).
  double k_one_norm() const;
  double m_one_norm() const;

 private:
  Mat K_ = nullptr;
  Mat M_ = nullptr;
};

}  // namespace chladni
