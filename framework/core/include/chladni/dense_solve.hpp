#pragma once
// The dense generalized eigensolve of a small pencil (Eigen), shared by every backend that meets
// a problem too small for an iterative method, and by the dense backend itself.
#include "chladni/solver_backend.hpp"

namespace chladni {

/// Returns the request.modes lowest modes, or, when request.shift is set, those nearest the shift
/// (ascending, as a shift-invert solver would); no size limit is applied here.
SolverResult solve_dense(const GeneralizedProblem& problem, const SolverRequest& request);

}  // namespace chladni
