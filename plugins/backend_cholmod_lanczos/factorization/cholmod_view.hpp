#pragma once
// The supernodal solves' view (supernodal_factor.hpp) of a CHOLMOD factor, in one place for the
// backend, its tests and its benchmark. CHOLMOD's header stays out of this one.
#include <optional>

#include "backend_cholmod_lanczos/factorization/supernodal_factor.hpp"

struct cholmod_factor_struct;

namespace chladni::cholmod_lanczos {

/// The factor's arrays, when it is a real double supernodal LLᵀ factor with int indices (CHOLMOD
/// may also leave a simplicial factor, and a 64-bit-index build has other index types).
std::optional<SupernodalFactor> supernodal_view(const cholmod_factor_struct* factor);

}  // namespace chladni::cholmod_lanczos
