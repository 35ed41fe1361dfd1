#pragma once
// The "eigen" backend: the lowest modes by shift-invert Lanczos (Spectra) on a sparse Cholesky
// factorization of K - σM (CHOLMOD), σ below the spectrum unless the scenario gives one.
#include "chladni/registry.hpp"

namespace chladni {

BackendEntry eigen_backend_entry();

}  // namespace chladni
