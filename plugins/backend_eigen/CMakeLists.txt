# Sparse shift-invert Lanczos (Spectra, or our block method) on a sparse Cholesky factorization
# (CHOLMOD). The block method calls the BLAS directly (dense_kernels.hpp); CHOLMOD links it too.
find_package(BLAS REQUIRED)
target_sources(chladni_builtin PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/eigen_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cholesky_shift_invert.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cholmod_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/inertia.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/supernodal_solve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/supernodal_schedule.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/worker_team.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cpu_features.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mass_matrix.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/team_products.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/supernodal_kernels_generic.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dense_kernels.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/block_orthogonalizer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/block_lanczos.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/block_shift_invert.cpp)
target_link_libraries(chladni_builtin PRIVATE BLAS::BLAS)

# The triangular-solve kernels once more for AVX2 + FMA, picked at run time on CPUs that have
# them (supernodal_solve.cpp), so the binaries stay portable: 1.4x faster at 10⁶ unknowns.
include(CheckCXXCompilerFlag)
include(CheckCXXSourceCompiles)
check_cxx_compiler_flag("-mavx2 -mfma" CHLADNI_COMPILER_HAS_AVX2)
# The target, not the host, must be x86-64 (CMAKE_SYSTEM_PROCESSOR names the host).
check_cxx_source_compiles("#if !defined(__x86_64__)\n#error not x86-64\n#endif\nint main() {}"
                          CHLADNI_TARGET_IS_X86_64)
if(CHLADNI_COMPILER_HAS_AVX2 AND CHLADNI_TARGET_IS_X86_64)
  set(avx2_kernels ${CMAKE_CURRENT_SOURCE_DIR}/supernodal_kernels_avx2.cpp)
  target_sources(chladni_builtin PRIVATE ${avx2_kernels})
  # Source properties are per directory: name the target's, which is not this one.
  set_source_files_properties(${avx2_kernels} TARGET_DIRECTORY chladni_builtin
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_compile_definitions(chladni_builtin PRIVATE CHLADNI_AVX2_KERNELS)
endif()
