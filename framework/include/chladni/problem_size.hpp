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
};

/// nnz(L) of a sparse Cholesky factor of a 2-D lattice problem: c·n·log2(n) with c = 2.5.
/// CHOLMOD with AMD on the 5-point membrane gives c = 1.66 at 150², 2.15 at 600², 2.24 at 1000²
/// (nnz(L) = 4.47e7) and 2.44 at 2000², so 2.5 bounds it from above up to a few million unknowns;
/// nested dissection (METIS, which CHOLMOD's automatic ordering also tries) stays below.
double lattice_cholesky_nonzeros(double unknowns);

}  // namespace chladni
