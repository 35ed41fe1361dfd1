add_executable(chladni main.cpp commands.cpp backend_arguments.cpp drive_command.cpp)
target_link_libraries(chladni PRIVATE chladni::framework chladni::builtin CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(chladni PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
