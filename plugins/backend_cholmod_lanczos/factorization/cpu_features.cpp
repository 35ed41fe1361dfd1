#include "backend_cholmod_lanczos/factorization/cpu_features.hpp"

namespace chladni::cholmod_lanczos {

bool use_avx2_kernels() {
#if defined(CHLADNI_AVX2_KERNELS) && defined(__x86_64__) && \
    (defined(__GNUC__) || defined(__clang__))
  static const bool supported = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return supported;
#else
  return false;
#endif
}

}  // namespace chladni::cholmod_lanczos
