#pragma once
// One SLEPc EPS solve of K x = λ M x (EPS_GHEP) for the modes nearest a target below the
// spectrum, and the collection of its results into a SolverResult: eigenvalues everywhere,
// M-normalised eigenvectors gathered on rank 0, residuals and norms for the framework.
#include <slepceps.h>

#include <string>

#include "backend_slepc/distributed_pencil.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

/// How the shifted systems are solved.
enum class EpsMethod {
  ShiftInvert,        ///< Krylov–Schur, shift-and-invert, MUMPS Cholesky of K − σM
  FactorizationFree,  ///< LOBPCG preconditioned by algebraic multigrid (BoomerAMG) on K − σM
};

struct EpsSettings {
  EpsMethod method = EpsMethod::ShiftInvert;
  long long ncv = 0;  ///< 0: SLEPc's default
};

class EpsSolver {
 public:
  EpsSolver(const DistributedPencil& pencil, std::pair<long long, long long> rows, MPI_Comm comm);
  ~EpsSolver();
  EpsSolver(const EpsSolver&) = delete;
  EpsSolver& operator=(const EpsSolver&) = delete;

  /// Configures the EPS from the request and settings; PETSc options (already in the
  /// database) override both through EPSSetFromOptions.
  void configure(const SolverRequest& request, const EpsSettings& settings, double target);
  /// Sets up (factorises) and solves; fills timings, iterations, status and results.
  SolverResult solve(int modes);
  /// What was run, e.g. "krylovschur, sinvert, preonly + cholesky (mumps)".
  std::string description() const;

 private:
  void configure_shift_invert();
  void configure_factorization_free();
  void set_start_vector(const SolverRequest& request);
  void collect(int modes, SolverResult& r) const;
  void store_mode(int index, int column, Vec x, Vec x0, VecScatter gather, SolverResult& r) const;
  double residual(Vec x, double lambda, double k_norm) const;

  const DistributedPencil& pencil_;
  std::pair<long long, long long> rows_;
  MPI_Comm comm_;
  EPS eps_ = nullptr;
};

}  // namespace chladni
