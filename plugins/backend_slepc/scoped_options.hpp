#pragma once
// Puts a solve's PETSc options into PETSc's options database for the lifetime of the object:
// first the scenario's (solver.options keys the schema does not declare, e.g. eps_tol), then
// the command line's (-eps_tol 1e-12), so the command line wins. EPSSetFromOptions reads them.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace chladni {

class ScopedOptions {
 public:
  ScopedOptions(const std::map<std::string, std::string>& scenario,
                const std::vector<std::string>& command_line);
  /// Restores the scenario keys as they were, so one solve's options do not leak into the next
  /// solve of the same process (the tests run many). Command-line options stay: they are the
  /// process's, and PETSc reads some (-log_view) at exit.
  ~ScopedOptions();
  ScopedOptions(const ScopedOptions&) = delete;
  ScopedOptions& operator=(const ScopedOptions&) = delete;

 private:
  void set(const std::string& name, const std::string& value);
  void apply_command_line(const std::vector<std::string>& tokens);
  std::map<std::string, std::optional<std::string>> previous_;  ///< name -> value before, if any
};

}  // namespace chladni
