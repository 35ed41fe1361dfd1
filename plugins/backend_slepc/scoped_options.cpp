#include "backend_slepc/scoped_options.hpp"

#include <petscsys.h>

#include <array>
#include <cstdlib>

#include "backend_slepc/petsc_failure.hpp"

namespace chladni {
namespace {

std::string option_name(const std::string& key) { return key.starts_with("-") ? key : "-" + key; }

std::optional<std::string> current_value(const std::string& name) {
  PetscBool set = PETSC_FALSE;
  std::array<char, 4096> buffer{};
  petsc_check(
      PetscOptionsGetString(nullptr, nullptr, name.c_str(), buffer.data(), buffer.size(), &set));
  if (set) return std::string(buffer.data());
  PetscBool present = PETSC_FALSE;  // a flag given without a value
  petsc_check(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &present));
  return present ? std::optional<std::string>("") : std::nullopt;
}

// PETSc's own reading of argv: a token is a value unless it starts with '-' and is no number.
bool is_value(const std::string& token) {
  if (token.empty() || token.front() != '-') return true;
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

}  // namespace

ScopedOptions::ScopedOptions(const std::map<std::string, std::string>& scenario,
                             const std::vector<std::string>& command_line) {
  for (const auto& [key, value] : scenario) {
    const std::string name = option_name(key);
    if (!previous_.count(name)) previous_[name] = current_value(name);
    set(name, value);
  }
  apply_command_line(command_line);
}

ScopedOptions::~ScopedOptions() {
  for (const auto& [name, value] : previous_) {
    if (value)
      PetscOptionsSetValue(nullptr, name.c_str(), value->empty() ? nullptr : value->c_str());
    else
      PetscOptionsClearValue(nullptr, name.c_str());
  }
}

void ScopedOptions::set(const std::string& name, const std::string& value) {
  petsc_check(PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str()));
}

void ScopedOptions::apply_command_line(const std::vector<std::string>& tokens) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string name = option_name(tokens[i]);
    const bool has_value = i + 1 < tokens.size() && is_value(tokens[i + 1]);
    set(name, has_value ? tokens[++i] : std::string());
    previous_.erase(name);  // the command line's value stays after the solve
    // Logging is normally switched on by PetscInitialize; -log_view arrives later, so start it.
    if (name == "-log_view") petsc_check(PetscLogDefaultBegin());
  }
}

}  // namespace chladni
