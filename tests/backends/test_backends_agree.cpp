// Dense and sparse backends agree on the same scenario: eigenvalues, residuals and eigenspaces
// (compared as subspaces, since a repeated eigenvalue has no preferred basis).
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace chladni;
using namespace chladni::test;

namespace {

const char* kSmallSheet = R"(
parameters: {Fs: 1, m: 1}
nodes:
  sheet: {type: lattice, nx: 24, ny: 24}
components:
  - {type: membrane_patch, on: sheet, Fs: $Fs, m: $m, left: free, right: free, bottom: free, top: free, corner_ties: 2}
  - {type: anchor_spring, at: sheet.corners, k: 0.5}
solver: {modes: 16}
)";

Solved with_backend(const std::string& text, const std::string& backend) {
  LoadOptions o;
  o.backend = backend;
  return solve_text(text, o);
}

}  // namespace

TEST_CASE("dense and eigen backends agree, including repeated pairs as subspaces", "[backends]") {
  const Solved dense = with_backend(kSmallSheet, "dense");
  const Solved sparse = with_backend(kSmallSheet, "eigen");
  REQUIRE(dense.modal.modes.size() == sparse.modal.modes.size());
  int pairs = 0;
  for (std::size_t k = 0; k < dense.modal.modes.size(); ++k) {
    const auto& a = dense.modal.modes[k];
    const auto& b = sparse.modal.modes[k];
    CHECK(relative_error(b.eigenvalue, a.eigenvalue) < 1e-10);
    CHECK(a.cluster == b.cluster);
    CHECK(a.multiplicity == b.multiplicity);
    CHECK(a.residual < 1e-12);
    CHECK(b.residual < 1e-12);
  }
  // Compare each cluster's eigenspace by principal angles.
  const auto& M = dense.system.problem.M;
  for (std::size_t k = 0; k < dense.modal.modes.size();) {
    const int m = dense.modal.modes[k].multiplicity;
    const int width = std::min<int>(m, static_cast<int>(dense.modal.modes.size() - k));
    const Eigen::VectorXd cosines = principal_cosines(dense.modal.vectors.middleCols(k, width),
                                                      sparse.modal.vectors.middleCols(k, width), M);
    INFO("cluster at mode " << k + 1 << " of width " << width);
    CHECK(cosines.minCoeff() > 1 - 1e-8);
    pairs += m == 2 ? 1 : 0;
    k += static_cast<std::size_t>(width);
  }
  CHECK(pairs >= 3);  // the square sheet has several exact pairs among its lowest modes
}

TEST_CASE("every backend's residual is tiny on a seed scenario", "[backends]") {
  // The dense backend is O(n^3): give it the seed's type-2 sheet at 24 x 24 rather than 50 x 50.
  std::string text = kSmallSheet;
  text.replace(text.find("  - {type: anchor_spring"), std::string::npos, "solver: {modes: 16}\n");
  for (const char* backend : {"eigen", "dense"}) {
    LoadOptions o;
    o.backend = backend;
    const Solved s = solve_text(text, o);
    for (const auto& m : s.modal.modes) {
      INFO(backend);
      CHECK(m.residual < 1e-10);
    }
  }
}

TEST_CASE("the same input gives bit-identical results run after run", "[backends]") {
  const Solved a = solve_file("scenarios/seed/membrane_fixed_50.yaml");
  const Solved b = solve_file("scenarios/seed/membrane_fixed_50.yaml");
  for (std::size_t k = 0; k < a.modal.modes.size(); ++k) {
    CHECK(a.modal.modes[k].eigenvalue == b.modal.modes[k].eigenvalue);
    CHECK(a.modal.modes[k].cluster == b.modal.modes[k].cluster);
  }
  CHECK((a.modal.vectors - b.modal.vectors).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("asking for more modes than unknowns is an input error", "[backends]") {
  const char* tiny = R"(
nodes: {s: {type: lattice, nx: 3, ny: 3}}
components: [{type: membrane_patch, on: s}]
solver: {modes: 10}
)";
  CHECK_THROWS_WITH(solve_text(tiny),
                    Catch::Contains("10 modes asked, but the problem has only 9 unknowns"));
}
