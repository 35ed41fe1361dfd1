#pragma once
// The backend's single-vector method: Spectra's shift-invert Lanczos (SymGEigsShiftSolver) on the
// operator (K − σM)⁻¹ of factorization/cholesky_shift_invert.hpp, one solve per Lanczos vector.
// The default below 2500 unknowns, where a single-vector Krylov space wastes the fewest solves.
#include "backend_cholmod_lanczos/factorization/cholesky_shift_invert.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni::cholmod_lanczos {

struct SpectraSolveOptions {
  FactorSettings factor;           ///< solver.options.factorization, ordering and solve
  long long ncv = 0;               ///< Krylov basis size (solver.options.ncv); 0 = automatic
  SymbolicCache* cache = nullptr;  ///< the backend's, reused between solves; optional
};

SolverResult solve_spectra_lanczos(const GeneralizedProblem& problem, const SolverRequest& request,
                                   const SpectraSolveOptions& options);

}  // namespace chladni::cholmod_lanczos
