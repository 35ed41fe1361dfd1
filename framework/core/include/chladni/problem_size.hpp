#pragma once
// The size of a problem before it is assembled, so that one too large for the machine is refused
// before it is allocated, and what a backend expects to need for it.
#include <string>

namespace chladni {

/// Estimates, in double precision: a hand-written scenario may ask for more than a 64-bit count.
struct ProblemSize {
  double nodes = 0;
  double unknowns = 0;  ///< nodes that are not fixed (an upper bound before the model is built)
  double nonzeros = 0;  ///< of K, both triangles
};

/// Memory a backend needs beyond the assembled K and M, and what it is for (for the message).
struct MemoryEstimate {
  double bytes = 0;
  std::string what;  ///< e.g. "Cholesky factor, nnz(L) ≈ 4.5e7"
  /// What the user can do when this is too much, as a clause after "To go on, " (e.g. "use a
  /// coarser lattice, or the factorization-free method: ..."); empty: the generic advice.
  std::string advice;
};

}  // namespace chladni
