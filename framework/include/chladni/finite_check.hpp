#pragma once
// The last guard before results are analysed and written: a backend that returned NaN or
// infinity (an ill-posed pencil, a breakdown) fails the solve instead of writing such numbers.
#include "chladni/solver_backend.hpp"

namespace chladni {

/// Marks `solved` failed, with a message naming the first bad value, and drops its eigenvalues
/// and vectors, when any of them is not finite; leaves a finite result untouched.
void reject_non_finite(SolverResult& solved);

}  // namespace chladni
