// The closed wire of seed §5: the free ring against its closed form, the steel ring's constants,
// and the limit of very stiff springs.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "physics_scenarios.hpp"

using namespace chladni;
using namespace chladni::physics_test;

namespace {

std::string steel_ring(double k, bool pinned) {
  // The seed's §5.2 ring; the springs are given by stiffness so the test can make them stiff.
  std::string text = R"(
parameters: {E: 2e11, I: 7.85398e-13, mu: 2.52898e-2}
components:
  - {type: closed_wire, name: wire, n: 80, length: 1, E: $E, I: $I, mu: $mu}
)";
  if (pinned)
    text += "fixed: {set: wire, indices: [1, 21, 41, 61]}\n";
  else
    text += fmt::format(
        "  - {{type: anchor_spring, name: springs, at: {{set: wire, indices: [1, 21, 41, 61]}}, "
        "k: {}}}\n",
        k);
  return text + "solver: {modes: 12}\n";
}

}  // namespace

TEST_CASE("free ring: (2 - 2cos(2 pi j/n))^2 with a zero mode, then pairs", "[closed_wire]") {
  const Built b = build("wire_free", {}, 15);
  const ModalResult r = solve(b);
  REQUIRE(r.modes.size() == 15);
  CHECK(r.modes[0].zero_mode);
  CHECK(r.modes[0].multiplicity == 1);
  CHECK(r.zero_modes == 1);
  for (std::size_t k = 1; k < r.modes.size(); ++k) {
    const int j = static_cast<int>((k + 1) / 2);  // modes 2,3 -> j = 1; 4,5 -> j = 2; ...
    const double s = 2 - 2 * std::cos(2 * std::numbers::pi * j / 100);
    INFO("mode " << k + 1 << ", j = " << j);
    CHECK(std::abs(r.modes[k].eigenvalue - s * s) <= 1e-10 * s * s);
    CHECK(r.modes[k].multiplicity == 2);
    CHECK(!r.modes[k].zero_mode);
  }
  CHECK(asymmetry(b.system.problem.K) == 0.0);
  CHECK(smallest_relative_eigenvalue(b.system.problem.K) >= -1e-10);
}

TEST_CASE("steel ring of seed §5.2: c_w = 2.5441e8 and c_s = 6.32666e4 Fc", "[closed_wire]") {
  for (double fc : {10.0, 100.0, 1000.0}) {
    const Built b = build("wire_four_springs", {{"Fc", fmt::format("{}", fc)}});
    const Eigen::MatrixXd A = dense(b.system.problem.M).inverse() * dense(b.system.problem.K);
    const double cw = -A(1, 0) / 4;  // the -4 c_w next to the diagonal
    CHECK(cw == Approx(2.5441e8).epsilon(1e-4));
    CHECK(A(2, 2) == Approx(6 * cw).epsilon(1e-14));
    CHECK(A(2, 0) == Approx(cw).epsilon(1e-14));
    CHECK(A(79, 0) == Approx(-4 * cw).epsilon(1e-14));  // the ring closes: node n next to node 1
    for (int node : {1, 21, 41, 61}) {
      const double cs = A(node - 1, node - 1) - 6 * cw;
      CHECK(cs == Approx(6.32666e4 * fc).epsilon(1e-5));
    }
    CHECK(asymmetry(b.system.problem.K) == 0.0);
    CHECK(smallest_relative_eigenvalue(b.system.problem.K) >= -1e-10);
  }
}

TEST_CASE("a ring on very stiff springs tends to the ring pinned at those nodes", "[closed_wire]") {
  const ModalResult pinned = solve(build_text(steel_ring(0, true)));
  double previous = 1;
  for (double k : {1e7, 1e9, 1e11}) {  // EI/h³ ≈ 3.2e4 N/m: springs 300 to 3e6 times stiffer
    const ModalResult r = solve(build_text(steel_ring(k, false)));
    double worst = 0;
    for (std::size_t j = 0; j < pinned.modes.size(); ++j)
      worst = std::max(worst, std::abs(r.modes[j].eigenvalue / pinned.modes[j].eigenvalue - 1));
    INFO("k = " << k << ": largest relative difference " << worst);
    CHECK(worst < previous / 50);  // the difference falls like 1/k
    previous = worst;
  }
  CHECK(previous < 1e-4);
}

TEST_CASE("a wire along a path: same spectrum as its own ring of the same nodes", "[closed_wire]") {
  // The boundary ring of a 6 x 6 lattice has 20 nodes, like a ring of n = 20.
  const ModalResult path = solve(build_text(R"(
nodes: {sheet: {type: lattice, nx: 6, ny: 6}}
components:
  - {type: closed_wire, name: wire, path: sheet.boundary, EI: 2, mu: 3, h: 0.5}
fixed: sheet.interior
solver: {modes: 9}
)"));
  const ModalResult ring = solve(build_text(R"(
components:
  - {type: closed_wire, name: wire, n: 20, EI: 2, mu: 3, length: 10}
solver: {modes: 9}
)"));
  for (int k = 0; k < 9; ++k) {
    CHECK(path.modes[k].zero_mode == ring.modes[k].zero_mode);
    CHECK(path.modes[k].eigenvalue == Approx(ring.modes[k].eigenvalue).epsilon(1e-10));
  }
}
