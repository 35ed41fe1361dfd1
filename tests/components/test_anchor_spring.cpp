// anchor_spring on a lattice: corners and v springs per edge, placed by the seed's formula
// floor(s(n-1)/(v+1)) + 1 (seed §6.3) or mirror-symmetrically, each adding Fc/b to K's diagonal.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

#include "physics_scenarios.hpp"
#include "support.hpp"

using namespace chladni;
using namespace chladni::physics_test;

namespace {

// A bare lattice held only by anchors; the membrane gives every node a mass.
Built anchored(long long nx, long long ny, long long v, const std::string& placement) {
  return build_text(fmt::format(R"(
nodes: {{sheet: {{type: lattice, nx: {}, ny: {}}}}}
components:
  - {{type: membrane_patch, name: canvas, on: sheet, left: free, right: free, bottom: free, top: free}}
  - type: anchor_spring
    name: springs
    at: [sheet.corners, {{set: sheet, per_edge: {}, placement: {}}}]
    Fc: 3
    b: 0.5
)",
                                nx, ny, v, placement));
}

// (i, j) of every node that carries an anchor, read back from K's diagonal: a free-edge node
// has membrane diagonal (number of neighbours)·Fs/d = 2 or 3, an anchor adds Fc/b = 6.
std::set<std::pair<long long, long long>> anchored_nodes(const Built& b) {
  std::set<std::pair<long long, long long>> out;
  const Eigen::VectorXd diagonal = b.system.problem.K.diagonal();
  for (Eigen::Index k = 0; k < diagonal.size(); ++k) {
    const Node& node = b.model.nodes.node(b.system.problem.dof_node[k]);
    const long long nx = b.model.nodes.group_of(b.system.problem.dof_node[k]).nx;
    const long long ny = b.model.nodes.group_of(b.system.problem.dof_node[k]).ny;
    const int neighbours = (node.i > 1) + (node.i < nx) + (node.j > 1) + (node.j < ny);
    const double extra = diagonal(k) - neighbours;
    if (extra > 0.5) {
      CHECK(extra == Approx(6.0));  // one anchor per node, even where sets overlap
      out.insert({node.i, node.j});
    }
  }
  return out;
}

long long seed_position(long long s, long long n, long long v) { return s * (n - 1) / (v + 1) + 1; }

}  // namespace

TEST_CASE("anchor_spring: corners plus v per edge at floor(s(n-1)/(v+1)) + 1", "[anchor_spring]") {
  for (auto [nx, ny, v] : {std::array<long long, 3>{150, 150, 3},
                           {20, 20, 18},
                           {13, 9, 4},
                           {10, 16, 5},
                           {12, 12, 0}}) {
    INFO(nx << " x " << ny << ", v = " << v);
    std::set<std::pair<long long, long long>> want = {{1, 1}, {nx, 1}, {nx, ny}, {1, ny}};
    for (long long s = 1; s <= v; ++s) {
      want.insert({seed_position(s, nx, v), 1});
      want.insert({seed_position(s, nx, v), ny});
      want.insert({1, seed_position(s, ny, v)});
      want.insert({nx, seed_position(s, ny, v)});
    }
    const Built b = anchored(nx, ny, v, "seed");
    CHECK(anchored_nodes(b) == want);
    CHECK(b.system.marks.at("spring").size() == want.size());
  }
  // The seed's 150-node edge with 3 springs: 38, 75, 112, one node off mirror symmetry (113).
  CHECK(edge_positions(150, 3, "seed") == std::vector<long long>{38, 75, 112});
}

TEST_CASE("edge placements stay between the corners, strictly increasing", "[anchor_spring]") {
  for (const char* placement : {"seed", "symmetric"})
    for (long long n = 3; n <= 60; ++n)
      for (long long v = 0; v <= n - 2; ++v) {
        const auto p = edge_positions(n, v, placement);
        INFO(placement << ": n = " << n << ", v = " << v);
        REQUIRE(p.size() == static_cast<std::size_t>(v));
        for (std::size_t s = 0; s < p.size(); ++s) {
          CHECK(p[s] >= 2);
          CHECK(p[s] <= n - 1);
          if (s > 0) CHECK(p[s] > p[s - 1]);
        }
      }
}

TEST_CASE("symmetric placement mirrors about the edge midpoint", "[anchor_spring]") {
  for (long long n = 3; n <= 60; ++n)
    for (long long v = 0; v <= n - 2; ++v) {
      const auto p = edge_positions(n, v, "symmetric");
      for (std::size_t s = 0; s < p.size(); ++s) {
        // An odd count on an even edge has its middle spring on the midpoint (n+1)/2, which is
        // not a node; that one spring cannot be mirrored, every other one must be.
        const bool middle = 2 * (s + 1) == static_cast<std::size_t>(v + 1);
        if (middle && n % 2 == 0) {
          // docs/scenario-format.md: it goes to the upper of the two nodes beside the midpoint.
          CHECK(p[s] == n / 2 + 1);
          continue;
        }
        INFO("n = " << n << ", v = " << v << ", s = " << s + 1);
        CHECK(p[s] + p[p.size() - 1 - s] == n + 1);
      }
    }
  // Through the component: the anchored set of a 13 x 9 sheet is mirror-symmetric both ways.
  const Built b = anchored(13, 9, 4, "symmetric");
  const auto nodes = anchored_nodes(b);
  for (auto [i, j] : nodes) {
    CHECK(nodes.count({14 - i, j}) == 1);
    CHECK(nodes.count({i, 10 - j}) == 1);
  }
}

TEST_CASE("a very stiff anchor leaves the sheet's modes non-zero: the limit of fixed corners",
          "[anchor_spring]") {
  // Zero modes were judged against ‖K‖₁, which four anchors of 1e12 N/m raise to 1e12 on a sheet
  // of Fs = 1: every mode came out as a "zero mode" with λ = 0. Now each mode is judged against
  // the stiffness it engages, and the sheet tends to the one with its corners fixed. Such
  // anchors are well inside the input range (finite_check.hpp), so they must be accepted.
  const std::string sheet = R"(
nodes: {sheet: {type: lattice, nx: 10, ny: 10}}
components:
  - {type: membrane_patch, on: sheet}
)";
  const chladni::test::Solved fixed =
      chladni::test::solve_text(sheet + "fixed: [sheet.corners]\nsolver: {modes: 6}\n");
  // At 1e15 the automatic shift, -1e-7·mean(K_ii/M_ii), is dragged to -4e6 by the four stiff
  // nodes, far below λ₁ = 0.16, and shift-invert keeps fewer digits (6e-8 measured); the input
  // is still accepted and no mode is taken for zero.
  for (const auto& [k, digits] : {std::pair{"1e12", 1e-9}, std::pair{"1e15", 1e-6}}) {
    INFO("anchors of k = " << k);
    const chladni::test::Solved anchored = chladni::test::solve_text(
        sheet + "  - {type: anchor_spring, at: sheet.corners, k: " + k + "}\nsolver: {modes: 6}\n");
    CHECK(anchored.modal.zero_modes == 0);
    REQUIRE(anchored.modal.modes.size() == fixed.modal.modes.size());
    for (std::size_t m = 0; m < fixed.modal.modes.size(); ++m) {
      INFO("mode " << m + 1);
      CHECK(anchored.modal.modes[m].eigenvalue ==
            Approx(fixed.modal.modes[m].eigenvalue).epsilon(digits));
    }
  }
}
