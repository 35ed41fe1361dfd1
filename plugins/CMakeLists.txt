# Built-in plugins: components and solver backends, each in its own folder, all registered in
# one visible list in register_builtin.cpp.
add_library(chladni_builtin STATIC register_builtin.cpp)
add_library(chladni::builtin ALIAS chladni_builtin)
target_include_directories(chladni_builtin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chladni_builtin PUBLIC chladni::framework PRIVATE Spectra::Spectra chladni_cholmod)

set(CHLADNI_BUILTIN_PLUGINS
  membrane_patch
  anchor_spring
  backend_dense
  backend_eigen
)
foreach(plugin IN LISTS CHLADNI_BUILTIN_PLUGINS)
  add_subdirectory(${plugin})
endforeach()
