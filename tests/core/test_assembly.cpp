// Assembly fills K and M straight into compressed columns (compressed_fill.hpp). These tests check
// it against an independent dense accumulation of the same entries, in scrambled order, with
// duplicates, zeros, fixed nodes, long columns and restricted rows.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "chladni/assembler.hpp"

namespace {

using namespace chladni;

struct Emitted {
  NodeId row, col;
  double value;
};

// Emits a fixed list of stiffness entries, each with its mirror, and a lumped mass per node.
class ListComponent final : public Component {
 public:
  ListComponent(std::vector<Emitted> entries, double mass)
      : entries_(std::move(entries)), mass_(mass) {}
  void assemble(const NodeModel& model, AssemblySink& sink) const override {
    for (const auto& e : entries_) {
      sink.add_stiffness(e.row, e.col, e.value);
      if (e.row != e.col) sink.add_stiffness(e.col, e.row, e.value);
    }
    for (NodeId id = 0; id < static_cast<NodeId>(model.size()); ++id)
      sink.add_lumped_mass(id, mass_);
  }

 private:
  std::vector<Emitted> entries_;
  double mass_;
};

// Random entries over `nodes` nodes: many short columns, node 0 tied to every other node (one
// long column), repeated pairs and explicit zeros.
std::vector<Emitted> scrambled_entries(NodeId nodes, std::mt19937& rng) {
  std::uniform_int_distribution<NodeId> pick(0, nodes - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Emitted> out;
  for (int k = 0; k < 6 * nodes; ++k) out.push_back({pick(rng), pick(rng), value(rng)});
  for (NodeId id = 1; id < nodes; ++id) out.push_back({0, id, value(rng)});
  for (int k = 0; k < nodes; ++k) out.push_back(out[static_cast<std::size_t>(k)]);  // repeats
  out.push_back({3, 5, 0.0});
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

Model list_model(NodeId nodes, std::vector<Emitted> entries, std::vector<NodeId> fixed) {
  Model model;
  model.nodes.add_chain("c", nodes, 1.0);
  model.components.push_back(std::make_unique<ListComponent>(std::move(entries), 2.0));
  model.fixed = std::move(fixed);
  return model;
}

// The same entries summed into a dense matrix over the unknowns, independently of assembly.
Eigen::MatrixXd dense_reference(const std::vector<Emitted>& entries,
                                const std::vector<long long>& node_dof, Eigen::Index n) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  const auto add = [&](NodeId r, NodeId c, double v) {
    const long long i = node_dof[static_cast<std::size_t>(r)];
    const long long j = node_dof[static_cast<std::size_t>(c)];
    if (i >= 0 && j >= 0) K(i, j) += v;
  };
  for (const auto& e : entries) {
    add(e.row, e.col, e.value);
    if (e.row != e.col) add(e.col, e.row, e.value);
  }
  return K;
}

bool columns_sorted(const SparseMatrix& A) {
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (int at = A.outerIndexPtr()[j] + 1; at < A.outerIndexPtr()[j + 1]; ++at)
      if (A.innerIndexPtr()[at - 1] >= A.innerIndexPtr()[at]) return false;
  return true;
}

}  // namespace

TEST_CASE("assembly sums every entry into sorted compressed columns", "[assembly]") {
  std::mt19937 rng(7);
  const NodeId nodes = 300;
  const auto entries = scrambled_entries(nodes, rng);
  const Model model = list_model(nodes, entries, {4, 17, 299});
  const AssembledSystem sys = assemble(model);
  const auto& p = sys.problem;
  REQUIRE(p.unknowns() == nodes - 3);
  const Eigen::MatrixXd want = dense_reference(entries, p.node_dof, p.unknowns());
  CHECK((Eigen::MatrixXd(p.K) - want).cwiseAbs().maxCoeff() <= 1e-12 * want.cwiseAbs().maxCoeff());
  CHECK(p.K.isCompressed());
  CHECK(columns_sorted(p.K));
  CHECK(columns_sorted(p.M));
  CHECK(p.mass_is_diagonal);
  CHECK(Eigen::VectorXd(p.M.diagonal()).isApproxToConstant(2.0));
  // No duplicate survives: one stored entry per distinct position given (explicit zeros too).
  std::set<std::pair<long long, long long>> positions;
  for (const auto& e : entries) {
    const long long i = p.node_dof[static_cast<std::size_t>(e.row)];
    const long long j = p.node_dof[static_cast<std::size_t>(e.col)];
    if (i >= 0 && j >= 0) positions.insert({i, j}), positions.insert({j, i});
  }
  CHECK(p.K.nonZeros() == static_cast<Eigen::Index>(positions.size()));
}

TEST_CASE("restricted rows keep only those rows, summed the same", "[assembly]") {
  std::mt19937 rng(11);
  const NodeId nodes = 120;
  const auto entries = scrambled_entries(nodes, rng);
  const Model model = list_model(nodes, entries, {0});
  const auto rows = [](long long) { return std::optional<std::pair<long long, long long>>({30, 70}); };
  const AssembledSystem sys = assemble(model, rows);
  const auto& p = sys.problem;
  Eigen::MatrixXd want = dense_reference(entries, p.node_dof, p.unknowns());
  want.topRows(30).setZero();
  want.bottomRows(p.unknowns() - 70).setZero();
  CHECK((Eigen::MatrixXd(p.K) - want).cwiseAbs().maxCoeff() <= 1e-12);
}

TEST_CASE("an unbalanced component is refused as not symmetric", "[assembly]") {
  class OneSided final : public Component {
   public:
    void assemble(const NodeModel&, AssemblySink& sink) const override {
      for (NodeId id = 0; id < 3; ++id) sink.add_stiffness(id, id, 2.0), sink.add_mass(id, id, 1.0);
      sink.add_stiffness(0, 2, -1.0);  // without its mirror (2, 0)
    }
  };
  Model model;
  model.nodes.add_chain("c", 3, 1.0);
  model.components.push_back(std::make_unique<OneSided>());
  CHECK_THROWS_WITH(assemble(model), Catch::Contains("not symmetric"));
}
