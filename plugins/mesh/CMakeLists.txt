# The gmsh `mesh` node source, built as the run-time module libchladni_nodes_mesh.so
# (cmake/chladniModule.cmake) so that the chladni program does not link gmsh (GPL-2+): it is
# opened only when a scenario names `type: mesh`. Optional: built when gmsh is found (Debian
# libgmsh-dev; see plugins/CMakeLists.txt).
chladni_add_plugin(chladni_nodes_mesh
  ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/outline.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_mesher.cpp)
target_include_directories(chladni_nodes_mesh PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_include_directories(chladni_nodes_mesh SYSTEM PRIVATE ${CHLADNI_GMSH_INCLUDE_DIR})
target_link_libraries(chladni_nodes_mesh PRIVATE ${CHLADNI_GMSH_LIBRARY})
chladni_module(chladni_nodes_mesh)
