// The supernodal solve kernels for baseline x86-64 (or any other architecture).
#define CHLADNI_KERNELS kernels_generic
#include "backend_cholmod_lanczos/factorization/supernodal_kernels.inc"
