#pragma once
// PETSc-style backend options on the command line (`-eps_tol 1e-12`, `-st_pc_type lu`,
// `-log_view`). They use a single dash and names CLI11 cannot know, so they are taken out of
// argv before CLI11 parses it and handed to the backend through SolverRequest.
#include <string>
#include <string_view>
#include <vector>

namespace chladni::cli {

/// True for a token that starts a backend option, e.g. "-eps_nev" or "-log_view".
bool is_backend_option(std::string_view token);

/// Removes every backend option (and its value, when the next token is one) from argv, updating
/// argc, and returns them in order. A value is the next token unless it looks like an option
/// itself (starts with '-' and is not a number), as PETSc reads its options.
std::vector<std::string> take_backend_arguments(int& argc, char** argv);

}  // namespace chladni::cli
