#pragma once
// The "dense" backend: every mode of the dense pencil (K, M), for small problems and as a
// reference for the sparse backends.
#include "chladni/registry.hpp"

namespace chladni {

BackendEntry dense_backend_entry();

/// The dense solve itself, shared with the sparse backend for problems too small for Lanczos.
/// Returns the request.modes lowest modes, or, when request.shift is set, those nearest the shift
/// (ascending, as a shift-invert solver would); no size limit is applied here.
SolverResult solve_dense(const GeneralizedProblem& problem, const SolverRequest& request);

}  // namespace chladni
