# A chladni plugin, built against an installed chladni:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<chladni prefix> && cmake --build build
#   ctest --test-dir build       # Leissa's plates, convergence, and the Chladni figures
cmake_minimum_required(VERSION 3.22)
project(kirchhoff_plate VERSION 1.0.0 LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(chladni 0.1 REQUIRED)

# build/libkirchhoff_plate.so, as the scenarios' `plugins:` lists expect.
chladni_add_plugin(kirchhoff_plate src/plugin.cpp src/kirchhoff_plate.cpp src/plate_energy.cpp)
set_target_properties(kirchhoff_plate PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The checks run the installed chladni on the scenarios and compare with Leissa.
enable_testing()
add_executable(plate_checks tests/plate_checks.cpp)
target_compile_features(plate_checks PRIVATE cxx_std_20)
target_compile_definitions(plate_checks PRIVATE
  CHLADNI_EXE="$<TARGET_FILE:chladni::chladni>"
  PLATE_PLUGIN="$<TARGET_FILE:kirchhoff_plate>"
  PLATE_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  PLATE_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/checks")
add_dependencies(plate_checks kirchhoff_plate)
foreach(check simply_supported free clamped figures)
  add_test(NAME plate_${check} COMMAND plate_checks ${check})
  set_tests_properties(plate_${check} PROPERTIES TIMEOUT 300)
endforeach()
