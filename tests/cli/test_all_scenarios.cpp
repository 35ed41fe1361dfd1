// Every scenario shipped in scenarios/ loads, builds, assembles and solves with its own
// settings, converges, is proven complete by inertia, and every mode is accurate by its
// Davis–Kahan angle bound (the backward-error residual alone passes a reinforced-fabric mode
// contaminated by 1 % of another): a scenario in the tree can never rot.
#include <catch2/catch.hpp>
#include <filesystem>

#include "chladni/study_sections.hpp"
#include "support.hpp"

using namespace chladni;
using namespace chladni::test;

TEST_CASE("every file in scenarios/ runs", "[scenarios]") {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(source_path("scenarios")))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 14);
  for (const auto& f : files) {
    INFO(f.string());
    const Solved s =
        solve_scenario(load_scenario(f.string(), builtin_registry(), with_study_sections()));
    CHECK(s.modal.solver.status == SolveStatus::Converged);
    CHECK(static_cast<int>(s.modal.modes.size()) == s.scenario.solver.request.modes);
    CHECK(s.modal.completeness.status == "verified");
    for (const auto& m : s.modal.modes) {
      CHECK(m.residual < 1e-9);
      CHECK(m.angle_bound >= 0);
      CHECK(m.angle_bound < 1e-6);
    }
  }
}
