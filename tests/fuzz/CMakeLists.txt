# The libFuzzer target (CHLADNI_FUZZ=ON, clang only); tests/fuzz/run.sh builds and runs it.
add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE chladni::studies chladni::builtin)
target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer)

# Every saved crash input replays as a test of the fuzz build (the plain suite replays them too,
# in test_fuzz_regressions.cpp): every file at any depth but documentation (*.md), the selection
# run.sh and test_fuzz_regressions.cpp make, hidden files left out too.
file(GLOB_RECURSE CHLADNI_FUZZ_REGRESSIONS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
list(FILTER CHLADNI_FUZZ_REGRESSIONS EXCLUDE REGEX "(\\.md|/\\.[^/]*)$")
if(CHLADNI_FUZZ_REGRESSIONS)
  enable_testing()
  add_test(NAME fuzz_regressions COMMAND fuzz_scenario_loader -timeout=1 ${CHLADNI_FUZZ_REGRESSIONS})
endif()
