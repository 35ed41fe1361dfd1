#pragma once
// The threads of the BLAS library underneath the sparse Cholesky factorization. OpenBLAS starts
// one thread per core and lets them spin while waiting; when a sweep already runs one point per
// core, those threads fight the workers for the cores (measured: each solve 4-5x slower), so a
// parallel sweep gives each worker a single-threaded BLAS.
namespace chladni {

/// Sets the BLAS thread count when the BLAS in use can (OpenBLAS); returns the previous count,
/// or 0 when the BLAS offers no such control. Looked up at run time, so any BLAS links.
int set_blas_threads(int threads);

/// The BLAS's present thread count, or 0 when the BLAS in use does not say (not OpenBLAS).
int blas_thread_count();

/// Sets the BLAS's threads for a scope and restores them at its end.
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads) : previous_(set_blas_threads(threads)) {}
  ~ScopedBlasThreads() {
    if (previous_ > 0) set_blas_threads(previous_);
  }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_;
};

}  // namespace chladni
