#include "huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace chladni::cli {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";

bool solving_command(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string command = argv[1];
  return command == "run" || command == "drive" || command == "sweep";
}

// "always [madvise] never": huge pages only for memory that asks (with "always" every large
// allocation gets them already, with "never" none can).
bool kernel_gives_huge_pages_on_request() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(in, modes);
  return modes.find("[madvise]") != std::string::npos;
}

bool already_asked() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return tunables && std::strstr(tunables, kTunable);
}

bool opted_out() {
  const char* setting = std::getenv("CHLADNI_HUGEPAGES");
  return setting && std::string(setting) == "0";
}

// Under valgrind, /proc/self/exe is valgrind's tool, which must not be executed in its place.
bool running_as_chladni() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return !ec && self.filename().string().rfind("chladni", 0) == 0;
}

}  // namespace

void restart_with_huge_pages(int argc, char** argv) {
  if (!solving_command(argc, argv) || already_asked() || opted_out()) return;
  if (!kernel_gives_huge_pages_on_request() || !running_as_chladni()) return;
  const char* old = std::getenv("GLIBC_TUNABLES");
  std::string tunables = std::string(kTunable) + "=1";
  if (old && *old) tunables = std::string(old) + ":" + tunables;
  if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // the exec failed: carry on as we are
  if (old) ::setenv("GLIBC_TUNABLES", old, 1);
}

}  // namespace chladni::cli
