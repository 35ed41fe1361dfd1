#pragma once
// The "eigen" backend: the lowest modes by shift-invert Lanczos (Spectra) on a sparse Cholesky
// factorization of K - σM (CHOLMOD), σ below the spectrum unless the scenario gives one.
#include "chladni/registry.hpp"

namespace chladni {

BackendEntry eigen_backend_entry();

/// nnz(L) of CHOLMOD's factor of a 2-D lattice problem: c·n·log2(n) with c = 2.5, for the
/// memory estimate (docs/performance.md has the measured c).
double lattice_cholesky_nonzeros(double unknowns);

}  // namespace chladni
