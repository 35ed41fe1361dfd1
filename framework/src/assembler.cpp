#include "chladni/assembler.hpp"

#include <fmt/format.h>

#include <cmath>

namespace chladni {
namespace {

struct Entry {
  NodeId row, col;
  double value;
};

// Collects component entries with global node ids; the matrix is built once at the end.
class TripletSink final : public AssemblySink {
 public:
  void add_stiffness(NodeId r, NodeId c, double v) override { k_.push_back({r, c, v}); }
  void add_mass(NodeId r, NodeId c, double v) override { m_.push_back({r, c, v}); }
  void mark_node(NodeId node, std::string_view tag) override {
    marks_[std::string(tag)].push_back(node);
  }
  std::vector<Entry> k_, m_;
  std::map<std::string, std::vector<NodeId>> marks_;
};

SparseMatrix to_matrix(const std::vector<Entry>& entries, const std::vector<long long>& node_dof,
                       Eigen::Index n, const NodeModel& nodes, const char* what) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size());
  for (const auto& e : entries) {
    if (e.row < 0 || e.col < 0 || e.row >= static_cast<NodeId>(node_dof.size()) ||
        e.col >= static_cast<NodeId>(node_dof.size()))
      throw std::logic_error(fmt::format("a component wrote {} at node ({}, {}), which does not exist",
                                         what, e.row, e.col));
    if (!std::isfinite(e.value))
      throw InputError(SourceMark{}, "",
                       fmt::format("{} entry at {} is not finite ({})", what,
                                   nodes.describe(e.row), e.value));
    const long long r = node_dof[e.row], c = node_dof[e.col];
    // A fixed node has zero displacement: its rows and columns drop out.
    if (r >= 0 && c >= 0) triplets.emplace_back(static_cast<int>(r), static_cast<int>(c), e.value);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  return A;
}

double relative_asymmetry(const SparseMatrix& K) {
  const SparseMatrix diff = SparseMatrix(K.transpose()) - K;
  double max_k = 0, max_d = 0;
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it) max_k = std::max(max_k, std::fabs(it.value()));
  for (int c = 0; c < diff.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(diff, c); it; ++it)
      max_d = std::max(max_d, std::fabs(it.value()));
  return max_k > 0 ? max_d / max_k : 0;
}

void check_mass(const AssembledSystem& sys, const NodeModel& nodes) {
  const Eigen::VectorXd m = sys.problem.M.diagonal();
  std::vector<std::string> massless;
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (!(m[i] > 0)) massless.push_back(nodes.describe(sys.problem.dof_node[i]));
  if (massless.empty()) return;
  const std::size_t shown = std::min<std::size_t>(massless.size(), 5);
  throw InputError(SourceMark{}, "",
                   fmt::format("{} free node(s) have no positive mass (e.g. {}); every node that "
                               "is not fixed needs mass from some component",
                               massless.size(),
                               fmt::join(massless.begin(), massless.begin() + shown, ", ")));
}

}  // namespace

AssembledSystem assemble(const Model& model) {
  TripletSink sink;
  for (const auto& c : model.components) c->assemble(model.nodes, sink);

  AssembledSystem sys;
  auto& p = sys.problem;
  constexpr long long kUnnumbered = -2;
  p.node_dof.assign(model.nodes.size(), kUnnumbered);
  for (NodeId id : model.fixed) p.node_dof[id] = -1;
  for (NodeId id = 0; id < static_cast<NodeId>(model.nodes.size()); ++id)
    if (p.node_dof[id] == kUnnumbered) {
      p.node_dof[id] = static_cast<long long>(p.dof_node.size());
      p.dof_node.push_back(id);
    }
  const auto n = static_cast<Eigen::Index>(p.dof_node.size());
  sys.fixed_nodes = static_cast<long long>(model.nodes.size()) - n;
  if (n == 0)
    throw InputError(SourceMark{}, "fixed", "every node is fixed; there are no unknowns to solve for");

  p.K = to_matrix(sink.k_, p.node_dof, n, model.nodes, "stiffness");
  p.M = to_matrix(sink.m_, p.node_dof, n, model.nodes, "mass");
  p.mass_is_diagonal = p.M.nonZeros() <= n;
  sys.entries = static_cast<long long>(sink.k_.size() + sink.m_.size());
  sys.marks = std::move(sink.marks_);
  sys.asymmetry = std::max(relative_asymmetry(p.K), relative_asymmetry(p.M));
  if (sys.asymmetry > 1e-12)
    throw std::logic_error(fmt::format(
        "the assembled matrices are not symmetric (relative asymmetry {:.3g}); a component "
        "emitted unbalanced entries",
        sys.asymmetry));
  check_mass(sys, model.nodes);
  return sys;
}

}  // namespace chladni
