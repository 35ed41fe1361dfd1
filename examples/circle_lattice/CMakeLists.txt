# A node-source plugin, built against an installed chladni:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<chladni prefix> && cmake --build build
#   ctest --test-dir build       # the drum against Bessel's zeros, convergence, and its figures
cmake_minimum_required(VERSION 3.22)
project(circle_lattice VERSION 1.0.0 LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(chladni 0.1 REQUIRED)

# build/libcircle_lattice.so, as scenarios/drum.yaml's `plugins:` list expects.
chladni_add_plugin(circle_lattice src/circle_lattice.cpp)
set_target_properties(circle_lattice PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The checks run the installed chladni on the drum and compare with the circular membrane.
enable_testing()
add_executable(drum_checks tests/drum_checks.cpp)
target_compile_features(drum_checks PRIVATE cxx_std_20)
target_compile_definitions(drum_checks PRIVATE
  CHLADNI_EXE="$<TARGET_FILE:chladni::chladni>"
  CIRCLE_PLUGIN="$<TARGET_FILE:circle_lattice>"
  DRUM_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/scenarios/drum.yaml"
  DRUM_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/checks")
add_dependencies(drum_checks circle_lattice)
foreach(check bessel convergence figures)
  add_test(NAME drum_${check} COMMAND drum_checks ${check})
  set_tests_properties(drum_${check} PROPERTIES TIMEOUT 300)
endforeach()
