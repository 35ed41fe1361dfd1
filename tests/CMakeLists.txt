find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB CHLADNI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(chladni_tests ${CHLADNI_TEST_SOURCES})
target_link_libraries(chladni_tests PRIVATE chladni::framework chladni::builtin Catch2::Catch2)
if(TARGET chladni::figures)
  target_link_libraries(chladni_tests PRIVATE chladni::figures)
endif()
target_compile_definitions(chladni_tests PRIVATE
  CHLADNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHLADNI_BINARY="$<TARGET_FILE:chladni>")
add_dependencies(chladni_tests chladni)
catch_discover_tests(chladni_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
