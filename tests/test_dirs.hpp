#pragma once
// Where a test's files go: a folder of its own per test case and process, so that tests run side
// by side (ctest -j) never share a file. test_main.cpp removes a test case's folder when the
// test case passed and keeps it, for inspection, when it failed.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cctype>
#include <filesystem>
#include <string>

namespace chladni::test {

/// `name` with every character that is not a letter, digit, '-' or '.' made '_'.
inline std::string file_safe(const std::string& name) {
  std::string s = name.substr(0, 80);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  return s;
}

/// <tmp>/chladni_tests/<test case>_<pid>: the folder of test case `test` in this process.
inline std::filesystem::path test_root(const std::string& test) {
  return std::filesystem::temp_directory_path() / "chladni_tests" /
         (file_safe(test) + "_" + std::to_string(::getpid()));
}

/// A folder for the running test case alone, emptied when the test case first asks for it:
/// test_root(<test case>)/<name>. Two test cases, or two processes running the same one, never
/// get the same folder.
inline std::filesystem::path test_dir(const std::string& name = "") {
  namespace fs = std::filesystem;
  static std::string prepared;  // the test case whose folder was last emptied
  const std::string test = Catch::getResultCapture().getCurrentTestName();
  const fs::path root = test_root(test);
  if (prepared != test) {
    fs::remove_all(root);
    prepared = test;
  }
  const fs::path dir = name.empty() ? root : root / name;
  fs::create_directories(dir);
  return dir;
}

/// Removes test case `test`'s folder in this process, if it made one.
inline void remove_test_dir(const std::string& test) {
  std::error_code ec;
  std::filesystem::remove_all(test_root(test), ec);
}

}  // namespace chladni::test
