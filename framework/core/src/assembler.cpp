#include "chladni/assembler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "chladni/finite_check.hpp"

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
  /// Entries that follow belong to the next component (scenario order).
  void begin_component() {
    k_begin_.push_back(k_.size());
    m_begin_.push_back(m_.size());
  }
  /// The component (index) whose entries hold position `at` of k_ ('K') or m_ ('M').
  std::size_t component_of(char matrix, std::size_t at) const {
    const auto& begin = matrix == 'K' ? k_begin_ : m_begin_;
    const auto after = std::upper_bound(begin.begin(), begin.end(), at);
    return static_cast<std::size_t>(after - begin.begin()) - 1;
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
  // Entries are appended component by component; these are where each component's begin, so
  // that a bad entry can be traced to its component without storing a tag per entry.
  std::vector<std::size_t> k_begin_, m_begin_;
};

SparseMatrix to_matrix(const std::vector<Entry>& entries, const std::vector<long long>& node_dof,
                       Eigen::Index n, const char* what) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size());
  for (const auto& e : entries) {
    if (e.row < 0 || e.col < 0 || e.row >= static_cast<NodeId>(node_dof.size()) ||
        e.col >= static_cast<NodeId>(node_dof.size()))
      throw std::logic_error(fmt::format(
          "a component wrote {} at node ({}, {}), which does not exist", what, e.row, e.col));
    const long long r = node_dof[e.row], c = node_dof[e.col];
    // A fixed node has zero displacement: its rows and columns drop out.
    if (r >= 0 && c >= 0) triplets.emplace_back(static_cast<int>(r), static_cast<int>(c), e.value);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  return A;
}

// ---- Tracing a bad entry back to the component and parameter behind it ----

const char* matrix_name(char matrix) { return matrix == 'K' ? "stiffness" : "mass"; }

// How far a value is from 1 in orders of magnitude; a parameter furthest from 1 is the likeliest
// cause of an entry or an eigenvalue scale double precision cannot carry.
double decades_from_one(double v) {
  return v == 0 || !std::isfinite(v) ? HUGE_VAL : std::fabs(std::log10(std::fabs(v)));
}

using GivenReals = std::vector<std::pair<std::string, double>>;

// The given real parameter furthest from 1 in orders of magnitude; "" when none was given.
std::string most_extreme(const GivenReals& given) {
  const auto it = std::max_element(given.begin(), given.end(), [](const auto& a, const auto& b) {
    return decades_from_one(a.second) < decades_from_one(b.second);
  });
  return it == given.end() ? std::string() : it->first;
}

// What to do, with the parameters given so that the user sees the whole combination.
std::string units_advice(const GivenReals& given) {
  const std::string advice = "choose units that bring the parameters nearer 1";
  if (given.empty()) return advice;
  std::vector<std::string> listed;
  for (const auto& [name, value] : given) listed.push_back(fmt::format("{} = {:.3g}", name, value));
  return fmt::format("{} (given: {})", advice, fmt::join(listed, ", "));
}

// A diagnostic at the component's most extreme real parameter (at the component when it was
// given none).
Diagnostic blame(const ComponentSpec& spec, const std::string& problem) {
  const GivenReals given = spec.params.given_reals();
  // An unnamed component is named after its type; saying it twice helps nobody.
  const std::string who =
      spec.name == spec.type ? spec.type : fmt::format("{} '{}'", spec.type, spec.name);
  return spec.params.diagnose(most_extreme(given),
                              fmt::format("{} {}; {}", who, problem, units_advice(given)));
}

// An input error for a problem caused by component `c`, pointed at it when the model knows the
// scenario entry behind it (a model built by hand may not).
InputError component_error(const Model& model, std::size_t c, const std::string& problem) {
  if (c < model.specs.size()) {
    DiagnosticList list;
    list.add(blame(model.specs[c], problem));
    return InputError(std::move(list));
  }
  return InputError(SourceMark{}, "", fmt::format("component {} {}", c, problem));
}

// Throws when a component emitted a NaN or an infinity: its parameters overflowed on the way.
void check_emitted_finite(const TripletSink& sink, const Model& model) {
  for (const char matrix : {'K', 'M'}) {
    const auto& entries = matrix == 'K' ? sink.k_ : sink.m_;
    for (std::size_t at = 0; at < entries.size(); ++at) {
      if (std::isfinite(entries[at].value)) continue;
      throw component_error(
          model, sink.component_of(matrix, at),
          fmt::format("gives a {} entry at {} that is not finite ({}): its parameters overflow "
                      "double precision",
                      matrix_name(matrix), model.nodes.describe(entries[at].row),
                      entries[at].value));
    }
  }
}

// The component whose entries add the most (in magnitude) to entry (row, col) of K or M.
std::size_t main_contributor(const TripletSink& sink, const GeneralizedProblem& p,
                             const ScaleProblem& bad) {
  const auto& entries = bad.matrix == 'K' ? sink.k_ : sink.m_;
  std::vector<double> share;
  for (std::size_t at = 0; at < entries.size(); ++at) {
    const Entry& e = entries[at];
    if (p.node_dof[e.row] != bad.row || p.node_dof[e.col] != bad.col) continue;
    const std::size_t c = sink.component_of(bad.matrix, at);
    if (share.size() <= c) share.resize(c + 1, 0.0);
    share[c] += std::fabs(e.value);
  }
  return static_cast<std::size_t>(std::max_element(share.begin(), share.end()) - share.begin());
}

std::string where(const GeneralizedProblem& p, const NodeModel& nodes, const ScaleProblem& bad) {
  const std::string row = nodes.describe(p.dof_node[bad.row]);
  if (bad.row == bad.col) return "at " + row;
  return fmt::format("between {} and {}", row, nodes.describe(p.dof_node[bad.col]));
}

// What is wrong with the pencil, as said of the component behind it.
std::string describe_scale_problem(const GeneralizedProblem& p, const NodeModel& nodes,
                                   const ScaleProblem& bad) {
  using Kind = ScaleProblem::Kind;
  const std::string at = where(p, nodes, bad);
  const char* what = matrix_name(bad.matrix);
  switch (bad.kind) {
    case Kind::NotFinite:
      return fmt::format("adds to {} entries {} that sum to {}", what, at, bad.value);
    case Kind::EntryOutOfRange: {
      const bool large = std::fabs(bad.value) > 1;
      return fmt::format(
          "makes the {} entry {} {:.3g}, {} than {:g}: the solvers square entries, which would "
          "{} double precision",
          what, at, bad.value, large ? "larger" : "smaller", large ? kLargestScale : kSmallestScale,
          large ? "overflow" : "underflow");
    }
    case Kind::RatioTooLarge:
    case Kind::RatioTooSmall: {
      const bool large = bad.kind == Kind::RatioTooLarge;
      return fmt::format(
          "makes the eigenvalue scale K/M {} {:.3g} / {:.3g} = {:.3g}, {} than {:g}: the solvers "
          "square eigenvalues, which would {} double precision",
          at, p.K.coeff(bad.row, bad.row), p.M.coeff(bad.row, bad.row), bad.value,
          large ? "larger" : "smaller", large ? kLargestScale : kSmallestScale,
          large ? "overflow" : "underflow");
    }
  }
  return {};
}

// Throws when the assembled pencil holds entries or an eigenvalue scale that double precision
// cannot carry through a solve (finite_check.hpp), naming the component behind it.
void check_scale(const TripletSink& sink, const AssembledSystem& sys, const Model& model) {
  const auto bad = first_ill_scaled(sys.problem, sys.owned_rows);
  if (!bad) return;
  throw component_error(model, main_contributor(sink, sys.problem, *bad),
                        describe_scale_problem(sys.problem, model.nodes, *bad));
}

double relative_asymmetry(const SparseMatrix& K) {
  const SparseMatrix diff = SparseMatrix(K.transpose()) - K;
  double max_k = 0, max_d = 0;
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it)
      max_k = std::max(max_k, std::fabs(it.value()));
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
  throw InputError(
      SourceMark{}, "",
      fmt::format("{} free node(s) have no positive mass (e.g. {}); every node that "
                  "is not fixed needs mass from some component",
                  massless.size(), fmt::join(massless.begin(), massless.begin() + shown, ", ")));
}

// The symmetry a process can check: that of its diagonal block, since the mirror of an entry in
// another process's columns was assembled there.
double owned_asymmetry(const SparseMatrix& A,
                       const std::optional<std::pair<long long, long long>>& rows) {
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

AssembledSystem assemble_scenario(const ModelSpec& scenario, const Model& model,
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
    throw InputError(SourceMark{}, "fixed",
                     "every node is fixed; there are no unknowns to solve for");
  if (owned_rows) sys.owned_rows = owned_rows(n);

  TripletSink sink(p.node_dof, sys.owned_rows);
  for (const auto& c : model.components) {
    sink.begin_component();
    c->assemble(model.nodes, sink);
  }
  check_emitted_finite(sink, model);
  p.K = to_matrix(sink.k_, p.node_dof, n, "stiffness");
  p.M = to_matrix(sink.m_, p.node_dof, n, "mass");
  p.mass_is_diagonal = p.M.nonZeros() <= n;
  sys.entries = static_cast<long long>(sink.k_.size() + sink.m_.size());
  sys.marks = std::move(sink.marks_);
  sys.asymmetry =
      std::max(owned_asymmetry(p.K, sys.owned_rows), owned_asymmetry(p.M, sys.owned_rows));
  if (sys.asymmetry > 1e-12)
    throw std::logic_error(fmt::format(
        "the assembled matrices are not symmetric (relative asymmetry {:.3g}); a component "
        "emitted unbalanced entries",
        sys.asymmetry));
  check_mass(sys, model.nodes);
  check_scale(sink, sys, model);
  return sys;
}

}  // namespace chladni
