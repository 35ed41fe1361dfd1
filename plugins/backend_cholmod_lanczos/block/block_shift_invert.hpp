#pragma once
// The cholmod_lanczos backend's block method: block Lanczos (block_lanczos.hpp) on the shift-invert
// operator W = (K − σM)⁻¹M, whose block solves share one pass over the Cholesky factor.
#include "backend_cholmod_lanczos/factorization/cholesky_shift_invert.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni::cholmod_lanczos {

struct BlockSolveOptions {
  FactorSettings factor;     ///< solver.options.factorization, ordering and solve
  long long block_size = 0;  ///< 0 = automatic
  long long basis_size = 0;  ///< Krylov basis vectors kept (solver.options.ncv); 0 = automatic
  SymbolicCache* cache = nullptr;  ///< the backend's, reused between solves; optional
};

SolverResult solve_block_lanczos(const GeneralizedProblem& problem, const SolverRequest& request,
                                 const BlockSolveOptions& options);

}  // namespace chladni::cholmod_lanczos
