#include "chladni/content_hash.hpp"

#include <fmt/format.h>

#include <cstdint>

namespace chladni {

std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

}  // namespace chladni
