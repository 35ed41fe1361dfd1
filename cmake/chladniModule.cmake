# Run-time modules (docs/architecture.md): libraries that chladni ships and opens only when they
# are needed (the slepc backend, MPI for sweeps), so that PETSc, SLEPc and MPI stay out of every
# run that does not use them. They sit at the same place relative to the executable in the build
# tree and in an installed prefix (<prefix>/bin/chladni, <prefix>/lib/chladni/modules/), where the
# program finds them (framework/cli/module_path.cpp). Project-internal: not installed.
set(CHLADNI_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/chladni/modules)
file(RELATIVE_PATH CHLADNI_MODULES_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/chladni/modules)
get_filename_component(CHLADNI_MODULE_DIR ${PROJECT_BINARY_DIR}/bin/${CHLADNI_MODULES_FROM_BIN}
                       ABSOLUTE)

# chladni_module(<target>): makes the MODULE library <target> one of the run-time modules: built
# into CHLADNI_MODULE_DIR, installed into CHLADNI_MODULE_INSTALL_DIR (finding the installed core
# library two folders up), and built whenever the chladni program is.
function(chladni_module target)
  file(RELATIVE_PATH to_libdir ${CMAKE_INSTALL_FULL_LIBDIR}/chladni/modules
       ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CHLADNI_MODULE_DIR}
    INSTALL_RPATH "$ORIGIN/${to_libdir}")
  install(TARGETS ${target} LIBRARY DESTINATION ${CHLADNI_MODULE_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY CHLADNI_MODULES ${target})
endfunction()
