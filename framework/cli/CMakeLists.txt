add_executable(chladni main.cpp commands.cpp backend_arguments.cpp drive_command.cpp
  sweep_command.cpp process_group.cpp module_path.cpp)
target_link_libraries(chladni PRIVATE chladni::studies chladni::builtin CLI11::CLI11
  nlohmann_json::nlohmann_json)
set_target_properties(chladni PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Where the program finds its run-time modules, relative to itself (cmake/chladniModule.cmake).
target_compile_definitions(chladni PRIVATE CHLADNI_MODULES_FROM_BIN="${CHLADNI_MODULES_FROM_BIN}")
# `mpirun -np N chladni sweep` spreads the points over the processes (process_group.cpp).
find_package(MPI COMPONENTS C)
option(CHLADNI_WITH_MPI "Spread sweep points over MPI processes" ${MPI_C_FOUND})
if(CHLADNI_WITH_MPI)
  target_link_libraries(chladni PRIVATE MPI::MPI_C)
  target_compile_definitions(chladni PRIVATE CHLADNI_WITH_MPI)
endif()
get_property(chladni_modules GLOBAL PROPERTY CHLADNI_MODULES)
if(chladni_modules)
  add_dependencies(chladni ${chladni_modules})
endif()
