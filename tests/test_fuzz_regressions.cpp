// Inputs the fuzzer once crashed or hung on (tests/fuzz/regressions/) now give input errors.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_one_input.hpp"
#include "support.hpp"

namespace fs = std::filesystem;

TEST_CASE("saved fuzz inputs replay without a crash", "[fuzz]") {
  const fs::path dir = chladni::test::source_path("tests/fuzz/regressions");
  int replayed = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().front() == '.' || e.path().extension() == ".md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    INFO(e.path().filename().string());
    CHECK_NOTHROW(chladni::fuzz::fuzz_one_input(text.str()));
    ++replayed;
  }
  SUCCEED(replayed << " inputs replayed");
}
