# The YAML scenario reader. yaml-cpp is on its interface because a study's section reader
# (scenario_sections.hpp) reads YAML nodes with yaml_values.hpp; core has no YAML.
add_library(chladni_scenario STATIC
  src/yaml_values.cpp
  src/scenario_sections.cpp
  src/scenario_loader.cpp
  src/scenario_plugins.cpp
  src/scenario_name.cpp)
add_library(chladni::scenario ALIAS chladni_scenario)
target_include_directories(chladni_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(chladni_scenario PUBLIC chladni::core yaml-cpp)
