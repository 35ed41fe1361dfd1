// The supernodal solve kernels compiled with -mavx2 -mfma (see CMakeLists.txt), chosen at run
// time only on a CPU that has both.
#define CHLADNI_KERNELS kernels_avx2
#include "backend_cholmod_lanczos/factorization/supernodal_kernels.inc"
