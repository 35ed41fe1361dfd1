target_sources(chladni_builtin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/membrane_triangles.cpp)
