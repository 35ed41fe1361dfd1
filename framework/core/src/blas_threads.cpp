#include "chladni/blas_threads.hpp"

#include <dlfcn.h>

namespace chladni {

int set_blas_threads(int threads) {
  using Setter = void (*)(int);
  using Getter = int (*)();
  const auto set = reinterpret_cast<Setter>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  const auto get = reinterpret_cast<Getter>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (!set || !get) return 0;
  const int previous = get();
  set(threads);
  return previous;
}

int blas_thread_count() {
  using Getter = int (*)();
  const auto get = reinterpret_cast<Getter>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return get ? get() : 0;
}

}  // namespace chladni
