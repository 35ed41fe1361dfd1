#include "chladni/assembler.hpp"

#include <fmt/format.h>

#include <cmath>

#include "chladni/lattice_mirrors.hpp"

namespace chladni {
namespace {

struct Entry {
  NodeId row, col;
  double value;
};

// Collects component entries with global node ids; the matrix is built once at the end. In a
// distributed solve it drops entries of rows another process owns as they arrive, so no process
// holds the whole pencil's entries.
class TripletSink final : public AssemblySink {
 public:
  TripletSink(const std::vector<long long>& node_dof,
              std::optional<std::pair<long long, long long>> rows)
      : node_dof_(node_dof), rows_(rows) {}
  void add_stiffness(NodeId r, NodeId c, double v) override {
    if (keep(r)) k_.push_back({r, c, v});
  }
  void add_mass(NodeId r, NodeId c, double v) override {
    if (keep(r)) m_.push_back({r, c, v});
  }
  void mark_node(NodeId node, std::string_view tag) override {
    marks_[std::string(tag)].push_back(node);
  }
  std::vector<Entry> k_, m_;
  std::map<std::string, std::vector<NodeId>> marks_;

 private:
  // Invalid node ids are kept so that to_matrix reports them.
  bool keep(NodeId row) const {
    if (!rows_ || row < 0 || row >= static_cast<NodeId>(node_dof_.size())) return true;
    const long long dof = node_dof_[row];
    return dof >= rows_->first && dof < rows_->second;
  }
  const std::vector<long long>& node_dof_;
  std::optional<std::pair<long long, long long>> rows_;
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
  const auto [first, last] = sys.owned_rows.value_or(std::pair<long long, long long>{0, m.size()});
  for (Eigen::Index i = first; i < last; ++i)
    if (!(m[i] > 0)) massless.push_back(nodes.describe(sys.problem.dof_node[i]));
  if (massless.empty()) return;
  const std::size_t shown = std::min<std::size_t>(massless.size(), 5);
  throw InputError(SourceMark{}, "",
                   fmt::format("{} free node(s) have no positive mass (e.g. {}); every node that "
                               "is not fixed needs mass from some component",
                               massless.size(),
                               fmt::join(massless.begin(), massless.begin() + shown, ", ")));
}

// The symmetry a process can check: that of its diagonal block, since the mirror of an entry in
// another process's columns was assembled there.
double owned_asymmetry(const SparseMatrix& A, const std::optional<std::pair<long long, long long>>& rows) {
  if (!rows) return relative_asymmetry(A);
  const auto len = static_cast<Eigen::Index>(rows->second - rows->first);
  const auto at = static_cast<Eigen::Index>(rows->first);
  return relative_asymmetry(SparseMatrix(A.block(at, at, len, len)));
}

// Unknowns are the nodes that are not fixed, numbered in node order.
void number_unknowns(const Model& model, GeneralizedProblem& p) {
  constexpr long long kUnnumbered = -2;
  p.node_dof.assign(model.nodes.size(), kUnnumbered);
  for (NodeId id : model.fixed) p.node_dof[id] = -1;
  for (NodeId id = 0; id < static_cast<NodeId>(model.nodes.size()); ++id)
    if (p.node_dof[id] == kUnnumbered) {
      p.node_dof[id] = static_cast<long long>(p.dof_node.size());
      p.dof_node.push_back(id);
    }
}

}  // namespace

AssembledSystem assemble_scenario(const Scenario& scenario, const Model& model,
                                  const RowOwnership& owned_rows) {
  try {
    return assemble(model, owned_rows);
  } catch (const InputError& e) {
    throw e.in_file(scenario.file);
  }
}

AssembledSystem assemble(const Model& model, const RowOwnership& owned_rows) {
  AssembledSystem sys;
  auto& p = sys.problem;
  number_unknowns(model, p);
  const auto n = static_cast<Eigen::Index>(p.dof_node.size());
  sys.fixed_nodes = static_cast<long long>(model.nodes.size()) - n;
  if (n == 0)
    throw InputError(SourceMark{}, "fixed", "every node is fixed; there are no unknowns to solve for");
  if (owned_rows) sys.owned_rows = owned_rows(n);

  TripletSink sink(p.node_dof, sys.owned_rows);
  for (const auto& c : model.components) c->assemble(model.nodes, sink);
  p.K = to_matrix(sink.k_, p.node_dof, n, model.nodes, "stiffness");
  p.M = to_matrix(sink.m_, p.node_dof, n, model.nodes, "mass");
  p.mass_is_diagonal = p.M.nonZeros() <= n;
  sys.entries = static_cast<long long>(sink.k_.size() + sink.m_.size());
  sys.marks = std::move(sink.marks_);
  sys.asymmetry = std::max(owned_asymmetry(p.K, sys.owned_rows), owned_asymmetry(p.M, sys.owned_rows));
  if (sys.asymmetry > 1e-12)
    throw std::logic_error(fmt::format(
        "the assembled matrices are not symmetric (relative asymmetry {:.3g}); a component "
        "emitted unbalanced entries",
        sys.asymmetry));
  check_mass(sys, model.nodes);
  // Mirrors are judged on the whole pencil; a process holding some rows cannot tell.
  if (!sys.owned_rows) p.mirrors = lattice_mirrors(model.nodes, p);
  return sys;
}

}  // namespace chladni
