# Sparse shift-invert Lanczos (Spectra) on a sparse Cholesky factorization (CHOLMOD).
target_sources(chladni_builtin PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/eigen_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cholesky_shift_invert.cpp)
