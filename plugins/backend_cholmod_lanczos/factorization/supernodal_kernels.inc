// Supernodal triangular solves with a block of right-hand sides, included by
// supernodal_kernels_generic.cpp and supernodal_kernels_avx2.cpp with CHLADNI_KERNELS set to the
// namespace: the same loops compiled for baseline x86-64 and for AVX2 + FMA.
//
// Why not CHOLMOD's own solve: it calls a BLAS routine per supernode, and a 5-point lattice's
// factor is mostly small supernodes, where the call overhead dominates (bench/solve_kernels.cpp
// times both; docs/performance.md, "Inside the cholmod_lanczos backend"). These loops take four
// columns of a supernode at a time, so each row of Z is loaded and stored once per four columns
// and the four accumulations are independent (no FMA latency chain).
//
// Only raw loops here, in an anonymous namespace: nothing with external linkage is compiled
// for AVX2 except the two entry points, so no AVX2 code can be picked by the linker for a
// function the generic build also defines.
#include <cstddef>

#include "backend_cholmod_lanczos/factorization/supernodal_factor.hpp"

namespace chladni::cholmod_lanczos::CHLADNI_KERNELS {
namespace {

struct Supernode {
  int first, cols, rows;
  const int* row;       // its row indices
  const double* value;  // rows x cols, column-major
};

Supernode supernode(const SupernodalFactor& L, std::size_t k) {
  return {L.super[k], L.super[k + 1] - L.super[k], L.pi[k + 1] - L.pi[k], L.s + L.pi[k],
          L.x + L.px[k]};
}

/// Z(j..j+3) ← L(j..j+3, j..j+3)⁻¹ Z(j..j+3), then the rows below lose L(r, j..j+3)·Z(j..j+3).
template <int B>
void forward_four(const Supernode& sn, int j, double* Z) {
  double* v = Z + static_cast<std::size_t>(sn.first + j) * B;
  const double* c0 = sn.value + static_cast<std::size_t>(j) * sn.rows;
  const double* c1 = c0 + sn.rows;
  const double* c2 = c1 + sn.rows;
  const double* c3 = c2 + sn.rows;
  for (int c = 0; c < B; ++c) {
    const double y0 = v[c] / c0[j];
    const double y1 = (v[B + c] - c0[j + 1] * y0) / c1[j + 1];
    const double y2 = (v[2 * B + c] - c0[j + 2] * y0 - c1[j + 2] * y1) / c2[j + 2];
    const double y3 = (v[3 * B + c] - c0[j + 3] * y0 - c1[j + 3] * y1 - c2[j + 3] * y2) / c3[j + 3];
    v[c] = y0, v[B + c] = y1, v[2 * B + c] = y2, v[3 * B + c] = y3;
  }
  for (int r = j + 4; r < sn.rows; ++r) {
    double* z = Z + static_cast<std::size_t>(sn.row[r]) * B;
    const double l0 = c0[r], l1 = c1[r], l2 = c2[r], l3 = c3[r];
    for (int c = 0; c < B; ++c)
      z[c] -= l0 * v[c] + l1 * v[B + c] + l2 * v[2 * B + c] + l3 * v[3 * B + c];
  }
}

template <int B>
void forward_one(const Supernode& sn, int j, double* Z) {
  double* v = Z + static_cast<std::size_t>(sn.first + j) * B;
  const double* col = sn.value + static_cast<std::size_t>(j) * sn.rows;
  for (int c = 0; c < B; ++c) v[c] /= col[j];
  for (int r = j + 1; r < sn.rows; ++r) {
    double* z = Z + static_cast<std::size_t>(sn.row[r]) * B;
    const double l = col[r];
    for (int c = 0; c < B; ++c) z[c] -= l * v[c];
  }
}

template <int B>
void forward_width(const SupernodalFactor& L, double* Z, SupernodeList list) {
  for (std::size_t i = 0; i < list.count; ++i) {
    const Supernode sn = supernode(L, static_cast<std::size_t>(list.index[i]));
    int j = 0;
    for (; j + 4 <= sn.cols; j += 4) forward_four<B>(sn, j, Z);
    for (; j < sn.cols; ++j) forward_one<B>(sn, j, Z);
  }
}

/// Z(j) ← (Z(j) − Σ_{r>j} L(r, j)·Z(r)) / L(j, j), for each of the up to three trailing columns
/// of a supernode that are not part of a group of four.
template <int B>
void backward_one(const Supernode& sn, int j, double* Z) {
  double* v = Z + static_cast<std::size_t>(sn.first + j) * B;
  const double* col = sn.value + static_cast<std::size_t>(j) * sn.rows;
  double a[B];
  for (int c = 0; c < B; ++c) a[c] = v[c];
  for (int r = j + 1; r < sn.rows; ++r) {
    const double* z = Z + static_cast<std::size_t>(sn.row[r]) * B;
    const double l = col[r];
    for (int c = 0; c < B; ++c) a[c] -= l * z[c];
  }
  for (int c = 0; c < B; ++c) v[c] = a[c] / col[j];
}

/// Columns j..j+3 at once: the rows beyond them accumulate into four sums, then the 4 x 4
/// upper triangle Lᵀ(j..j+3, j..j+3) is solved.
template <int B>
void backward_four(const Supernode& sn, int j, double* Z) {
  double* v = Z + static_cast<std::size_t>(sn.first + j) * B;
  const double* c0 = sn.value + static_cast<std::size_t>(j) * sn.rows;
  const double* c1 = c0 + sn.rows;
  const double* c2 = c1 + sn.rows;
  const double* c3 = c2 + sn.rows;
  double a0[B], a1[B], a2[B], a3[B];
  for (int c = 0; c < B; ++c)
    a0[c] = v[c], a1[c] = v[B + c], a2[c] = v[2 * B + c], a3[c] = v[3 * B + c];
  for (int r = j + 4; r < sn.rows; ++r) {
    const double* z = Z + static_cast<std::size_t>(sn.row[r]) * B;
    const double l0 = c0[r], l1 = c1[r], l2 = c2[r], l3 = c3[r];
    for (int c = 0; c < B; ++c) {
      const double zc = z[c];
      a0[c] -= l0 * zc, a1[c] -= l1 * zc, a2[c] -= l2 * zc, a3[c] -= l3 * zc;
    }
  }
  for (int c = 0; c < B; ++c) {
    const double y3 = a3[c] / c3[j + 3];
    const double y2 = (a2[c] - c2[j + 3] * y3) / c2[j + 2];
    const double y1 = (a1[c] - c1[j + 2] * y2 - c1[j + 3] * y3) / c1[j + 1];
    const double y0 = (a0[c] - c0[j + 1] * y1 - c0[j + 2] * y2 - c0[j + 3] * y3) / c0[j];
    v[c] = y0, v[B + c] = y1, v[2 * B + c] = y2, v[3 * B + c] = y3;
  }
}

template <int B>
void backward_width(const SupernodalFactor& L, double* Z, SupernodeList list) {
  for (std::size_t i = list.count; i-- > 0;) {
    const Supernode sn = supernode(L, static_cast<std::size_t>(list.index[i]));
    // The forward sweep grouped columns 0-3, 4-7, …; the backward one needs the columns after
    // a group solved first, so the leftover columns at the end go first, one at a time.
    int j = sn.cols;
    while (j % 4 != 0) backward_one<B>(sn, --j, Z);
    for (j -= 4; j >= 0; j -= 4) backward_four<B>(sn, j, Z);
  }
}

/// width is 1..kMaxKernelWidth: supernodal_solve.cpp cuts blocks into chunks of at most that.
template <template <int> class Sweep>
void dispatch(const SupernodalFactor& L, double* Z, int width, SupernodeList list) {
  switch (width) {
    case 1:
      return Sweep<1>::run(L, Z, list);
    case 2:
      return Sweep<2>::run(L, Z, list);
    case 3:
      return Sweep<3>::run(L, Z, list);
    case 4:
      return Sweep<4>::run(L, Z, list);
    case 5:
      return Sweep<5>::run(L, Z, list);
    case 6:
      return Sweep<6>::run(L, Z, list);
    case 7:
      return Sweep<7>::run(L, Z, list);
    default:
      return Sweep<8>::run(L, Z, list);
  }
}

template <int B>
struct Forward {
  static void run(const SupernodalFactor& L, double* Z, SupernodeList list) {
    forward_width<B>(L, Z, list);
  }
};
template <int B>
struct Backward {
  static void run(const SupernodalFactor& L, double* Z, SupernodeList list) {
    backward_width<B>(L, Z, list);
  }
};

}  // namespace

void forward(const SupernodalFactor& L, double* Z, int width, SupernodeList list) {
  dispatch<Forward>(L, Z, width, list);
}
void backward(const SupernodalFactor& L, double* Z, int width, SupernodeList list) {
  dispatch<Backward>(L, Z, width, list);
}

}  // namespace chladni::cholmod_lanczos::CHLADNI_KERNELS
