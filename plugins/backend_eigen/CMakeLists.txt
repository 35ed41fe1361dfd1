# Sparse shift-invert Lanczos (Spectra, or our block method) on a sparse Cholesky factorization
# (CHOLMOD). The block method calls the BLAS directly (dense_kernels.hpp); CHOLMOD links it too.
find_package(BLAS REQUIRED)
target_sources(chladni_builtin PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/eigen_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cholesky_shift_invert.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dense_kernels.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/block_orthogonalizer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/block_lanczos.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/block_shift_invert.cpp)
target_link_libraries(chladni_builtin PRIVATE BLAS::BLAS)
