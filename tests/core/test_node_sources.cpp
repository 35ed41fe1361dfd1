// Node sources: `nodes:` entries name registered sources; a lattice that holds only some points
// of its grid is assembled by membrane_patch with a missing neighbour as a fixed point, checked
// against a matrix built here by hand.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

namespace chladni {
namespace {

using test::builtin_registry;

// A 5 × 5 grid without its four corners: 21 nodes, each missing neighbour a fixed point.
bool plus_shape(long long i, long long j) {
  const bool corner = (i == 1 || i == 5) && (j == 1 || j == 5);
  return !corner;
}

Registry registry_with_plus() {
  Registry r;
  register_builtin(r);
  ParamSchema s;
  r.add_node_source({"test_plus", "a 5 x 5 grid without its corners", s,
                     [](const ParamSet&) { return 21.0; },
                     [](NodeModel& nodes, const std::string& name, const ParamSet&) {
                       return nodes.add_grid_subset(name, 5, 5, 1.0, 0, 0, plus_shape);
                     }});
  return r;
}

const char* kPlus = R"(
nodes:
  sheet: {type: test_plus}
components:
  - {type: membrane_patch, on: sheet, Fs: 2, m: 0.5}
solver: {modes: 8, backend: dense}
)";

TEST_CASE("a grid subset keeps grid positions, sets and lookups", "[node_sources]") {
  NodeModel nodes;
  const int g = nodes.add_grid_subset("p", 5, 5, 1.0, 0, 0, plus_shape);
  const NodeGroup& group = nodes.groups()[static_cast<std::size_t>(g)];
  CHECK(group.nodes.size() == 21);
  CHECK_FALSE(group.full_grid());
  CHECK(group.at(1, 1) == -1);
  CHECK(group.at(2, 1) == 0);  // the first node in natural order
  CHECK(group.at(6, 3) == -1);
  CHECK(nodes.node(group.at(3, 3)).x == 2.0);
  // Boundary: a neighbour missing (off the grid or a cut corner); interior: the 3 × 3 centre.
  CHECK(group.sets.at("interior").size() == 9);
  CHECK(group.sets.at("boundary").size() == 12);
  nodes.add_set(g, "rim", group.sets.at("boundary"));
  CHECK(nodes.resolve(NodeSelection{{NodeSelectionTerm{NodeSelectionTerm::Kind::Set, "p.rim"}}})
            .size() == 12);
}

TEST_CASE("membrane_patch on a grid subset: a missing neighbour is a fixed point",
          "[node_sources][membrane]") {
  const Registry r = registry_with_plus();
  const Scenario sc = load_scenario_text(kPlus, "plus.yaml", r, with_study_sections());
  const Model model = build_model(sc, r);
  const AssembledSystem sys = assemble(model);
  const NodeGroup& g = *model.nodes.find_group("sheet");
  // K = (Fs/d)·(4I − A) over the kept nodes (every node has four springs: to existing neighbours,
  // or to the fixed points standing in for grid points that are cut off or off the grid).
  const Eigen::Index n = static_cast<Eigen::Index>(g.nodes.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (long long j = 1; j <= 5; ++j)
    for (long long i = 1; i <= 5; ++i) {
      const NodeId a = g.at(i, j);
      if (a < 0) continue;
      K(a, a) = 4 * 2.0;
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (const NodeId b = g.at(i + di, j + dj); b >= 0) K(a, b) = -2.0;
    }
  CHECK((Eigen::MatrixXd(sys.problem.K) - K).norm() == 0.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K / 0.5);
  const ModalResult modal = solve_system(model, sys, sc, r);
  for (int k = 0; k < 8; ++k)
    CHECK(modal.modes[k].eigenvalue == Approx(eig.eigenvalues()[k]).epsilon(1e-12));
  // The plus shape keeps the square's mirrors: the canonical basis finds all three.
  CHECK(modal.symmetries == std::vector<std::string>{"x", "y", "diagonal"});
}

TEST_CASE("`missing: free` leaves a cut-off neighbour out", "[node_sources][membrane]") {
  const Registry r = registry_with_plus();
  std::string text = kPlus;
  text.replace(text.find("m: 0.5}"), 7, "m: 0.5, missing: free}");
  const Scenario sc = load_scenario_text(text, "plus.yaml", r, with_study_sections());
  const Model model = build_model(sc, r);
  const AssembledSystem sys = assemble(model);
  // Node (2, 1) has neighbours (1, 1) cut off, (3, 1) and (2, 2) kept, and (2, 0) off the grid
  // (the bottom edge, fixed by default): two springs to neighbours and one tie.
  const NodeId a = model.nodes.find_group("sheet")->at(2, 1);
  CHECK(sys.problem.K.coeff(a, a) == 3 * 2.0);
}

TEST_CASE("node sources: lattice is the default type, chain and ring are built in",
          "[node_sources]") {
  const Scenario sc = load_scenario_text(R"(
nodes:
  sheet: {nx: 4, ny: 3}
  line: {type: chain, n: 5, spacing: 0.5}
  loop: {type: ring, n: 8, circumference: 2}
components:
  - {type: membrane_patch, on: sheet}
  - {type: anchor_spring, at: line, k: 1}
  - {type: anchor_spring, name: loop_springs, at: loop, k: 1}
fixed: sheet.boundary
solver: {modes: 2, backend: dense}
)",
                                         "t.yaml", builtin_registry(), with_study_sections());
  REQUIRE(sc.node_sources.size() == 3);
  CHECK(sc.node_sources[0].type == "lattice");
  const Model model = build_model(sc, builtin_registry());
  CHECK(model.nodes.find_group("sheet")->nodes.size() == 12);
  CHECK(model.nodes.find_group("line")->kind == GroupKind::Chain);
  CHECK(model.nodes.find_group("loop")->kind == GroupKind::Ring);
  CHECK(model.nodes
            .resolve(NodeSelection{{NodeSelectionTerm{NodeSelectionTerm::Kind::Set, "line.last"}}})
            .size() == 1);
}

TEST_CASE("an unknown node source names the known ones", "[node_sources]") {
  try {
    load_scenario_text("nodes:\n  s: {type: latice, nx: 3, ny: 3}\ncomponents: []\n", "t.yaml",
                       builtin_registry(), with_study_sections());
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("t.yaml:2:") != std::string::npos);
    CHECK(m.find("nodes.s.type") != std::string::npos);
    CHECK(m.find("did you mean 'lattice'") != std::string::npos);
  }
}

}  // namespace
}  // namespace chladni
