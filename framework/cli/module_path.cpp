#include "module_path.hpp"

#include <cstdlib>
#include <filesystem>

namespace chladni::cli {
namespace fs = std::filesystem;

std::string module_path() {
  if (const char* path = std::getenv("CHLADNI_MODULE_PATH")) return path;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  // CHLADNI_MODULES_FROM_BIN: the modules folder relative to the executable's (CMakeLists.txt).
  const fs::path dir = (exe.parent_path() / CHLADNI_MODULES_FROM_BIN).lexically_normal();
  return fs::is_directory(dir, ec) ? dir.string() : std::string();
}

std::string find_module(std::string_view file_name) {
  const std::string list = module_path();
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(':', start), list.size());
    const fs::path item(list.substr(start, end - start));
    start = end + 1;
    if (item.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(item, ec)) {
      if (fs::is_regular_file(item / file_name, ec)) return (item / file_name).string();
    } else if (item.filename() == file_name && fs::is_regular_file(item, ec)) {
      return item.string();
    }
  }
  return {};
}

}  // namespace chladni::cli
