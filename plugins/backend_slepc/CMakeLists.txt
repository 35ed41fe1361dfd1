# SLEPc eigensolvers on PETSc matrices (optional: CHLADNI_WITH_SLEPC, see plugins/CMakeLists.txt).
target_sources(chladni_builtin PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/slepc_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/petsc_session.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scoped_options.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/distributed_pencil.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mumps_inertia.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eps_solver.cpp)
target_link_libraries(chladni_builtin PRIVATE PkgConfig::CHLADNI_SLEPC MPI::MPI_C)
target_compile_definitions(chladni_builtin PUBLIC CHLADNI_HAVE_SLEPC)
