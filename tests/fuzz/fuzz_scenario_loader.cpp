// libFuzzer target: the scenario loader, model builder and assembler on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_one_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  chladni::fuzz::fuzz_one_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
