# Built-in plugins: components and solver backends, each in its own folder, all registered in
# one visible list in register_builtin.cpp.
add_library(chladni_builtin STATIC register_builtin.cpp)
add_library(chladni::builtin ALIAS chladni_builtin)
# register_builtin.hpp is what the program, the tests and the benchmarks include.
target_include_directories(chladni_builtin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chladni_builtin PUBLIC chladni::core)

set(CHLADNI_BUILTIN_PLUGINS
  node_sources
  membrane_patch
  membrane_triangles
  plate
  anchor_spring
  string
  beam_segment
  closed_wire
  backend_dense
)
foreach(plugin IN LISTS CHLADNI_BUILTIN_PLUGINS)
  add_subdirectory(${plugin})
endforeach()

# The cholmod_lanczos backend (alias eigen) is a target of its own, with its own folders and
# namespace: Spectra, CHOLMOD and the BLAS stay behind it.
add_subdirectory(backend_cholmod_lanczos)
target_link_libraries(chladni_builtin PRIVATE chladni::backend_cholmod_lanczos)

# Optional: the slepc backend, built when PETSc and SLEPc are found through pkg-config (Debian:
# petsc-dev slepc-dev). Without them chladni builds and tests as before. It is not part of
# chladni_builtin but a run-time module (backend_slepc/CMakeLists.txt), so that the chladni
# program links neither PETSc nor MPI.
pkg_check_modules(CHLADNI_SLEPC IMPORTED_TARGET SLEPc PETSc)
find_package(MPI COMPONENTS C)
if(CHLADNI_SLEPC_FOUND AND MPI_C_FOUND)
  set(CHLADNI_SLEPC_AVAILABLE ON)
else()
  set(CHLADNI_SLEPC_AVAILABLE OFF)
endif()
option(CHLADNI_WITH_SLEPC "Build the slepc backend (needs PETSc, SLEPc and MPI)" ${CHLADNI_SLEPC_AVAILABLE})
if(CHLADNI_WITH_SLEPC)
  if(NOT CHLADNI_SLEPC_AVAILABLE)
    message(FATAL_ERROR "CHLADNI_WITH_SLEPC is ON but PETSc/SLEPc (pkg-config SLEPc, PETSc) or MPI was not found")
  endif()
  add_subdirectory(backend_slepc)
endif()

# Optional: the gmsh `mesh` node source, built when gmsh's C++ API is found (Debian
# libgmsh-dev). gmsh is GPL-2+, so the source is a run-time module (mesh/CMakeLists.txt) that
# only a scenario with `type: mesh` opens; the chladni program never links it.
find_path(CHLADNI_GMSH_INCLUDE_DIR gmsh.h)
find_library(CHLADNI_GMSH_LIBRARY gmsh)
if(CHLADNI_GMSH_INCLUDE_DIR AND CHLADNI_GMSH_LIBRARY)
  set(CHLADNI_GMSH_AVAILABLE ON)
else()
  set(CHLADNI_GMSH_AVAILABLE OFF)
endif()
option(CHLADNI_WITH_GMSH "Build the mesh node source (needs gmsh's C++ API)" ${CHLADNI_GMSH_AVAILABLE})
if(CHLADNI_WITH_GMSH)
  if(NOT CHLADNI_GMSH_AVAILABLE)
    message(FATAL_ERROR "CHLADNI_WITH_GMSH is ON but gmsh.h or libgmsh was not found (Debian: libgmsh-dev)")
  endif()
  add_subdirectory(mesh)
endif()
set(CHLADNI_WITH_GMSH ${CHLADNI_WITH_GMSH} PARENT_SCOPE)
