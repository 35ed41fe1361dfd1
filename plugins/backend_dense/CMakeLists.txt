# Dense generalized eigensolver (Eigen), exact and simple, for small problems and as a reference.
target_sources(chladni_builtin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dense_backend.cpp)
