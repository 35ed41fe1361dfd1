// `chladni fit` end to end through the program: the example of docs/fit.md fits, writes
// fit.json (fitted, uncertainty, pairs), summary.json and fit.png, and prints its table; a fit cut
// short exits 3 with a message; a mistyped name exits 2 with a suggestion and writes nothing. And
// `chladni drive` with a base excitation, through the program.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness.hpp"
#include "support.hpp"

using namespace chladni::test;
namespace fs = std::filesystem;

namespace {

std::string example_args(const fs::path& out) {
  return "fit '" + source_path("examples/fit/ruler.yaml") + "' --measured '" +
         source_path("examples/fit/ruler_measured.csv") + "' --fit EI,k --out '" + out.string() +
         "'";
}

}  // namespace

TEST_CASE("chladni fit: the example fits EI and k and writes fit.json and fit.png", "[fit][cli]") {
  const fs::path out = test_dir() / "fit";
  const CliRun r = run_chladni(example_args(out));
  INFO(r.output());
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("converged") && Catch::Contains("EI") &&
                        Catch::Contains("measured [Hz]"));
  const auto j = nlohmann::json::parse(read_text(out / "fit.json"));
  // The measured tones are synthetic, from EI = 0.5432 and k = 41.7 with 0.1 % errors: the fit
  // lands within two of its standard deviations of those values.
  const double EI = j["fitted"]["EI"], k = j["fitted"]["k"];
  const double sEI = j["uncertainty"]["EI"], sk = j["uncertainty"]["k"];
  CHECK(std::fabs(EI - 0.5432) < 2 * sEI);
  CHECK(std::fabs(k - 41.7) < 2 * sk);
  CHECK(sEI > 0);
  REQUIRE(j["pairs"].size() == 5);
  CHECK(j["pairs"][0]["mode"] == 1);
  CHECK(j["pairs"][4]["measured_hz"] == Approx(529.29));
  CHECK(j["converged"] == true);
  CHECK(fs::exists(out / "fit.png"));
  CHECK(fs::exists(out / "summary.json"));
}

TEST_CASE("chladni fit: cut short it exits 3, a mistyped name exits 2 and writes nothing",
          "[fit][cli]") {
  const fs::path dir = test_dir();
  const CliRun short_fit = run_chladni(example_args(dir / "short") + " --max-iterations 1");
  CHECK(short_fit.code == 3);
  CHECK_THAT(short_fit.err, Catch::Contains("did not converge"));
  const CliRun typo =
      run_chladni("fit '" + source_path("examples/fit/ruler.yaml") + "' --measured '" +
                  source_path("examples/fit/ruler_measured.csv") + "' --fit EJ --out '" +
                  (dir / "typo").string() + "'");
  CHECK(typo.code == 2);
  CHECK_THAT(typo.err, Catch::Contains("did you mean 'EI'"));
  CHECK(!fs::exists(dir / "typo"));
}

TEST_CASE("chladni drive: a base excitation writes the transmissibility and the total motion",
          "[drive][base][cli]") {
  const fs::path dir = test_dir();
  std::ofstream(dir / "post.yaml") << R"(
name: post
nodes: {sheet: {type: lattice, nx: 21, ny: 21}}
components: [{type: membrane_patch, on: sheet}]
fixed: [sheet.boundary]
solver: {modes: 12}
drive: {base: {amplitude: 0.002}, probes: [[0.5, 0.5]], frequency_range: {from: 0.001, to: 0.05, count: 50}}
)";
  const CliRun r = run_chladni("drive '" + (dir / "post.yaml").string() + "' --out '" +
                               (dir / "out").string() + "' --figures none");
  INFO(r.output());
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("base motion of 80 fixed node(s)") && Catch::Contains("|w|/U"));
  const auto j = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  CHECK(j["drive"]["base_amplitude"] == 0.002);
  // At 0.001 Hz, far below the first resonance, the sheet moves with its supports: |w|/U ≈ 1.
  std::ifstream frf(dir / "out" / "frf.csv");
  std::string header, first;
  std::getline(frf, header);
  std::getline(frf, first);
  CHECK_THAT(first, Catch::StartsWith("drive,0.001,1.00"));
}
