#include "backend_arguments.hpp"

#include <array>
#include <cstdlib>

namespace chladni::cli {
namespace {

// The option families of PETSc and SLEPc objects, and PETSc's global diagnostics.
constexpr std::array<std::string_view, 16> kPrefixes = {
    "-eps_", "-st_",  "-ksp_",     "-pc_",      "-mat_", "-bv_",  "-ds_",    "-rg_",
    "-fn_",  "-vec_", "-log_view", "-options_", "-info", "-mpi_", "-malloc", "-petsc"};

bool is_number(std::string_view token) {
  const std::string s(token);
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// A scenario file after a flag such as `-eps_view` is the scenario, not the flag's value.
bool is_value(const char* token) {
  const std::string_view t(token);
  if (t.ends_with(".yaml") || t.ends_with(".yml")) return false;
  return !t.empty() && (t.front() != '-' || is_number(t));
}

}  // namespace

bool is_backend_option(std::string_view token) {
  for (std::string_view prefix : kPrefixes)
    if (token.starts_with(prefix)) return true;
  return false;
}

std::vector<std::string> take_backend_arguments(int& argc, char** argv) {
  std::vector<std::string> taken;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--") {  // everything after "--" belongs to CLI11
      while (i < argc) argv[kept++] = argv[i++];
      break;
    }
    if (!is_backend_option(argv[i])) {
      argv[kept++] = argv[i];
      continue;
    }
    taken.emplace_back(argv[i]);
    if (i + 1 < argc && is_value(argv[i + 1]) && !is_backend_option(argv[i + 1]))
      taken.emplace_back(argv[++i]);
  }
  argc = kept;
  argv[argc] = nullptr;
  return taken;
}

}  // namespace chladni::cli
