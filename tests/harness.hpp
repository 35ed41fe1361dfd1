#pragma once
// The one way a test runs the chladni program; its files, and every other file a test writes, go
// into the test case's own folder (test_dirs.hpp). It links no chladni library: a test of any
// layer may use it.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_dirs.hpp"

namespace chladni::test {

/// What one run of the program gave.
struct CliRun {
  int code = -1;  ///< the exit code; 128 + the signal when a signal ended it
  std::string out, err;
  /// Both streams, stdout first, for checks that do not care which one a line went to.
  std::string output() const { return out + err; }
};

/// Runs `chladni ARGS` through the shell (ARGS is quoted as the caller wrote it), with `env`
/// ("NAME=VALUE ..."; empty: the test's own environment) before it, stdin from /dev/null, in
/// `cwd` (empty: the test's working directory). stdout and stderr are kept apart, in files of
/// the test's own folder.
inline CliRun run_chladni(const std::string& args, const std::string& env = "",
                          const std::filesystem::path& cwd = {}) {
  static std::atomic<int> runs{0};
  const auto base = test_dir("cli") / ("run_" + std::to_string(++runs));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  std::string cmd = env + " '" + std::string(CHLADNI_BINARY) + "' " + args + " > '" + out +
                    "' 2> '" + err + "' < /dev/null";
  if (!cwd.empty()) cmd = "cd '" + cwd.string() + "' && " + cmd;
  const int status = std::system(cmd.c_str());
  auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return {code, read(out), read(err)};
}

}  // namespace chladni::test
