# The framework: interfaces and machinery. It names no concrete component or backend.
# A shared library, so that the chladni executable, the tests and every run-time plugin use one
# copy of it: a plugin links libchladni_framework.so and resolves every symbol at link time
# (--no-undefined). Resolving plugin symbols from an -rdynamic executable instead would work only
# for the functions the executable happens to pull from a static archive.
add_library(chladni_framework SHARED
  src/diagnostics.cpp
  src/suggest.cpp
  src/content_hash.cpp
  src/expression.cpp
  src/parameter.cpp
  src/node_model.cpp
  src/assembly_sink.cpp
  src/registry.cpp
  src/solver_backend.cpp
  src/yaml_values.cpp
  src/scenario_loader.cpp
  src/model.cpp
  src/assembler.cpp
  src/modal_analysis.cpp
  src/canonical_basis.cpp
  src/lattice_mirrors.cpp
  src/drive_section.cpp
  src/sweep_section.cpp
  src/sweep_spec.cpp
  src/sweep_plan.cpp
  src/sweep_runner.cpp
  src/sweep_tracks.cpp
  src/sweep_outputs.cpp
  src/sweep_figures.cpp
  src/mode_tracking.cpp
  src/npy_matrix.cpp
  src/blas_threads.cpp
  src/harmonic_damping.cpp
  src/modal_response.cpp
  src/direct_response.cpp
  src/response_fields.cpp
  src/drive_load.cpp
  src/drive_run.cpp
  src/drive_outputs.cpp
  src/clusters.cpp
  src/completeness.cpp
  src/result_writers.cpp
  src/output_directory.cpp
  src/run_pipeline.cpp
  src/figure_outputs.cpp
  src/problem_size.cpp
  src/resource_guard.cpp
  src/finite_check.cpp
  src/plugin_loader.cpp
  src/scenario_plugins.cpp
)
add_library(chladni::framework ALIAS chladni_framework)
set_target_properties(chladni_framework PROPERTIES EXPORT_NAME framework)
target_include_directories(chladni_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chladni_framework PRIVATE ${CMAKE_DL_LIBS})
target_link_libraries(chladni_framework PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp
  PRIVATE nlohmann_json::nlohmann_json chladni::figures Threads::Threads)
target_compile_definitions(chladni_framework PUBLIC CHLADNI_VERSION="${PROJECT_VERSION}")
