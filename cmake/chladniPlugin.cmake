# chladni_add_plugin(<name> <source>...)
#
# Builds a chladni plugin: a MODULE library lib<name>.so that chladni loads at run time (from
# CHLADNI_PLUGIN_PATH or a scenario's `plugins:` list). It links chladni::core (and nothing else of chladni), so every
# symbol it uses is resolved when it is linked (--no-undefined) rather than when it is loaded,
# and it hides every symbol except its entry point (CHLADNI_PLUGIN_ENTRY exports that one), so two
# plugins cannot clash over a helper's name.
function(chladni_add_plugin name)
  if(NOT ARGN)
    message(FATAL_ERROR "chladni_add_plugin(${name}): give the plugin's source files")
  endif()
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE chladni::core)
  target_compile_features(${name} PRIVATE cxx_std_20)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${name} PRIVATE "LINKER:--no-undefined")
endfunction()
