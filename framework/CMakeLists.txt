# The framework: interfaces and machinery. It names no concrete component or backend.
add_library(chladni_framework STATIC
  src/diagnostics.cpp
  src/suggest.cpp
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
  src/clusters.cpp
  src/result_writers.cpp
  src/output_directory.cpp
  src/run_pipeline.cpp
  src/figure_outputs.cpp
)
add_library(chladni::framework ALIAS chladni_framework)
target_include_directories(chladni_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(chladni_framework PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp
  PRIVATE nlohmann_json::nlohmann_json chladni::figures Threads::Threads)
target_compile_definitions(chladni_framework PUBLIC CHLADNI_VERSION="${PROJECT_VERSION}")
