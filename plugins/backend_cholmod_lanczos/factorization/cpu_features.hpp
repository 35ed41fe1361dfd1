#pragma once
// Which build of the cholmod_lanczos backend's kernels this CPU runs (supernodal_kernels.inc):
// the AVX2 + FMA one when the build has it and the CPU supports both.
namespace chladni::cholmod_lanczos {

bool use_avx2_kernels();

}  // namespace chladni::cholmod_lanczos
