#pragma once
// Shell completion scripts (`chladni completion bash|zsh`), generated from the program's own
// command table, so that every subcommand and flag the parser knows is completed and no other.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace chladni::cli {

/// The shells `completion_script` writes for.
const std::vector<std::string>& completion_shells();

/// The completion script for `shell` (one of completion_shells()): subcommands, each one's flags,
/// and *.yaml / *.yml files for the scenario.
std::string completion_script(const CLI::App& app, const std::string& shell);

}  // namespace chladni::cli
