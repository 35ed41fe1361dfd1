#pragma once
// A read-only view of a CHOLMOD supernodal LLᵀ factor (int indices), the layout the block
// triangular solves of supernodal_solve.hpp walk. Plain arrays only, so that the kernels, built
// once per instruction set (supernodal_kernels.inc), see no library types.
#include <cstddef>

namespace chladni::cholmod_lanczos {

struct SupernodalFactor {
  int n = 0;                   ///< unknowns
  std::size_t nsuper = 0;      ///< supernodes
  const int* super = nullptr;  ///< first column of each supernode, nsuper + 1 entries
  const int* pi = nullptr;     ///< start of each supernode's row indices in `s`, nsuper + 1
  const int* px = nullptr;     ///< start of each supernode's values in `x`, nsuper + 1
  const int* s = nullptr;      ///< row indices; a supernode's own columns come first
  const double* x = nullptr;   ///< values, column-major nrows x ncols per supernode
  const int* perm = nullptr;   ///< fill-reducing permutation: row i of L is row perm[i] of A
};

/// Supernodes to sweep: forward in this order, backward in the reverse one. A list holds whole
/// subtrees (or ancestors after their descendants), so each sweep meets its dependencies.
struct SupernodeList {
  const int* index = nullptr;
  std::size_t count = 0;
};

/// The kernels, for row-major blocks Z (rows x width, width 1..8): the listed supernodes' part of
/// L·Z' = Z and Lᵀ·Z' = Z, in place. One set per instruction set; supernodal_solve.cpp picks one
/// at run time.
namespace kernels_generic {
void forward(const SupernodalFactor& L, double* Z, int width, SupernodeList list);
void backward(const SupernodalFactor& L, double* Z, int width, SupernodeList list);
}  // namespace kernels_generic
namespace kernels_avx2 {
void forward(const SupernodalFactor& L, double* Z, int width, SupernodeList list);
void backward(const SupernodalFactor& L, double* Z, int width, SupernodeList list);
}  // namespace kernels_avx2

constexpr int kMaxKernelWidth = 8;

}  // namespace chladni::cholmod_lanczos
