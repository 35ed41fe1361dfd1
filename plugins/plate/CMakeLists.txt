target_sources(chladni_builtin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plate_material.cpp)
