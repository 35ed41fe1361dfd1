#pragma once
// A result directory that appears only when complete: everything is written under a temporary
// name next to the target and renamed into place by commit().
#include <filesystem>
#include <string>

namespace chladni {

class OutputDirectory {
 public:
  /// Refuses (std::runtime_error) a target that exists and is not an earlier chladni result, so a
  /// user's own directory is never replaced.
  explicit OutputDirectory(std::filesystem::path target);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Where to write while the run is in progress.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  /// Atomically replaces the target with the staged directory.
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace chladni
