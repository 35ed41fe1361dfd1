# Benchmark programs (the Python scripts here time whole chladni runs; this one times the
# cholmod_lanczos backend's solve kernels against CHOLMOD's, see docs/performance.md).
add_executable(chladni_bench_solves solve_kernels.cpp)
target_link_libraries(chladni_bench_solves PRIVATE chladni::backend_cholmod_lanczos chladni_cholmod)
set_target_properties(chladni_bench_solves PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
