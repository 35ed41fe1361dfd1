# SLEPc eigensolvers on PETSc matrices (optional: CHLADNI_WITH_SLEPC, see plugins/CMakeLists.txt),
# built as the run-time module libchladni_backend_slepc.so (cmake/chladniModule.cmake), which
# the program opens only when the backend is chosen or listed: PETSc, SLEPc and MPI are loaded
# into no other run.
chladni_add_plugin(chladni_backend_slepc
  ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/slepc_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/petsc_session.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scoped_options.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/distributed_pencil.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mumps_inertia.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eps_solver.cpp)
target_include_directories(chladni_backend_slepc PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(chladni_backend_slepc PRIVATE PkgConfig::CHLADNI_SLEPC MPI::MPI_C)
chladni_module(chladni_backend_slepc)
