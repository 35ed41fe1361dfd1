#include "chladni/assembler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "chladni/finite_check.hpp"
#include "compressed_fill.hpp"

namespace chladni {
namespace {

using RowRange = std::optional<std::pair<long long, long long>>;

// Where the components' entries go, in two passes over the components: first each entry is
// checked and its column counted (and nodes are tagged), then each is written into its slot of
// the compressed matrices (compressed_fill.hpp). In a distributed solve, entries of rows another
// process owns are dropped as they arrive, so no process holds the whole pencil.
class PencilSink final : public AssemblySink {
 public:
  enum class Pass { Count, Fill };
  PencilSink(const std::vector<long long>& node_dof, RowRange rows, Eigen::Index n,
             const ProgressPhase& progress)
      : k_(n), m_(n), node_dof_(node_dof), rows_(rows), progress_(progress) {}

  void add_stiffness(NodeId r, NodeId c, double v) override { add(k_, 'K', r, c, v); }
  void add_mass(NodeId r, NodeId c, double v) override { add(m_, 'M', r, c, v); }
  void mark_node(NodeId node, std::string_view tag) override {
    if (pass_ == Pass::Count) marks_[std::string(tag)].push_back(node);
  }
  /// Entries that follow belong to component `index` (scenario order).
  void begin_component(std::size_t index) { component_ = index; }
  void start_filling() {
    pass_ = Pass::Fill;
    k_.start_filling();
    m_.start_filling();
    total_ = k_.entries() + m_.entries();
  }

  /// The first entry that was not finite: its matrix, component and row node.
  struct NonFinite {
    char matrix;
    std::size_t component;
    NodeId row;
    double value;
  };
  std::optional<NonFinite> non_finite;
  std::map<std::string, std::vector<NodeId>> marks_;
  CompressedFill k_, m_;

 private:
  void add(CompressedFill& to, char matrix, NodeId r, NodeId c, double v) {
    if (pass_ == Pass::Count) check(matrix, r, c, v);
    const long long row = node_dof_[static_cast<std::size_t>(r)];
    const long long col = node_dof_[static_cast<std::size_t>(c)];
    // A fixed node has zero displacement: its rows and columns drop out.
    if (row < 0 || col < 0 || !owned(row)) return;
    if (pass_ == Pass::Count) {
      to.count(static_cast<int>(col));
      return;
    }
    to.fill(static_cast<int>(row), static_cast<int>(col), v);
    constexpr long long kReportEvery = 1 << 18;
    if (++filled_ % kReportEvery == 0 && progress_) report();
  }
  void report() const {
    progress_.status(fmt::format("{:.0f} % of {:.3g} entries placed in K and M",
                                 100.0 * static_cast<double>(filled_) / static_cast<double>(total_),
                                 static_cast<double>(total_)));
  }
  void check(char matrix, NodeId r, NodeId c, double v) {
    const auto nodes = static_cast<NodeId>(node_dof_.size());
    if (r < 0 || c < 0 || r >= nodes || c >= nodes)
      throw std::logic_error(
          fmt::format("a component wrote {} at node ({}, {}), which does not exist",
                      matrix == 'K' ? "stiffness" : "mass", r, c));
    if (!std::isfinite(v) && !non_finite) non_finite = NonFinite{matrix, component_, r, v};
  }
  bool owned(long long dof) const { return !rows_ || (dof >= rows_->first && dof < rows_->second); }

  const std::vector<long long>& node_dof_;
  RowRange rows_;
  const ProgressPhase& progress_;
  Pass pass_ = Pass::Count;
  std::size_t component_ = 0;
  long long filled_ = 0, total_ = 0;
};

// Adds up, per component, the magnitudes it gives to one entry of K or M: on the error path
// only, to say which component a bad entry comes from.
class ShareSink final : public AssemblySink {
 public:
  ShareSink(const std::vector<long long>& node_dof, char matrix, Eigen::Index row, Eigen::Index col)
      : node_dof_(node_dof), matrix_(matrix), row_(row), col_(col) {}
  void add_stiffness(NodeId r, NodeId c, double v) override {
    if (matrix_ == 'K') add(r, c, v);
  }
  void add_mass(NodeId r, NodeId c, double v) override {
    if (matrix_ == 'M') add(r, c, v);
  }
  void mark_node(NodeId, std::string_view) override {}
  void begin_component(std::size_t index) {
    component_ = index;
    if (share.size() <= index) share.resize(index + 1, 0.0);
  }
  std::vector<double> share;

 private:
  void add(NodeId r, NodeId c, double v) {
    if (node_dof_[static_cast<std::size_t>(r)] == row_ &&
        node_dof_[static_cast<std::size_t>(c)] == col_)
      share[component_] += std::fabs(v);
  }
  const std::vector<long long>& node_dof_;
  char matrix_;
  Eigen::Index row_, col_;
  std::size_t component_ = 0;
};

template <class Sink>
void run_components(const Model& model, Sink& sink) {
  for (std::size_t c = 0; c < model.components.size(); ++c) {
    sink.begin_component(c);
    model.components[c]->assemble(model.nodes, sink);
  }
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
void check_emitted_finite(const PencilSink& sink, const Model& model) {
  if (!sink.non_finite) return;
  const auto& bad = *sink.non_finite;
  throw component_error(
      model, bad.component,
      fmt::format("gives a {} entry at {} that is not finite ({}): its parameters overflow "
                  "double precision",
                  matrix_name(bad.matrix), model.nodes.describe(bad.row), bad.value));
}

// The component whose entries add the most (in magnitude) to entry (row, col) of K or M, found
// by running the components once more: this is the error path, and keeping a tag per entry
// would cost every run.
std::size_t main_contributor(const Model& model, const GeneralizedProblem& p,
                             const ScaleProblem& bad) {
  ShareSink sink(p.node_dof, bad.matrix, bad.row, bad.col);
  run_components(model, sink);
  const auto& share = sink.share;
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
void check_scale(const AssembledSystem& sys, const Model& model) {
  const auto bad = first_ill_scaled(sys.problem, sys.owned_rows);
  if (!bad) return;
  throw component_error(model, main_contributor(model, sys.problem, *bad),
                        describe_scale_problem(sys.problem, model.nodes, *bad));
}

// A(row, col) of a compressed matrix whose columns are sorted (as CompressedFill leaves them).
double entry(const SparseMatrix& A, int row, int col) {
  const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[col];
  const int* end = A.innerIndexPtr() + A.outerIndexPtr()[col + 1];
  const int* at = std::lower_bound(begin, end, row);
  return at != end && *at == row ? A.valuePtr()[at - A.innerIndexPtr()] : 0.0;
}

// max |A - Aᵀ| / max |A| over the block of rows and columns [first, last), looking each mirror
// entry up in place rather than forming the transpose (which at 10⁶ unknowns cost a third of
// assembly).
double relative_asymmetry(const SparseMatrix& A, std::pair<long long, long long> block) {
  double max_a = 0, max_d = 0;
  const auto in_block = [&](long long i) { return i >= block.first && i < block.second; };
  for (int c = 0; c < A.outerSize(); ++c) {
    if (!in_block(c)) continue;
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
      if (!in_block(it.row())) continue;
      max_a = std::max(max_a, std::fabs(it.value()));
      max_d = std::max(max_d, std::fabs(it.value() - entry(A, c, static_cast<int>(it.row()))));
    }
  }
  return max_a > 0 ? max_d / max_a : 0;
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
double owned_asymmetry(const SparseMatrix& A, const RowRange& rows) {
  return relative_asymmetry(A, rows.value_or(std::pair<long long, long long>{0, A.rows()}));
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
                                  const RowOwnership& owned_rows, ProgressReporter* progress) {
  try {
    return assemble(model, owned_rows, progress);
  } catch (const InputError& e) {
    throw e.in_file(scenario.file);
  }
}

AssembledSystem assemble(const Model& model, const RowOwnership& owned_rows,
                         ProgressReporter* progress) {
  const ProgressPhase phase(progress, "assembly");
  AssembledSystem sys;
  auto& p = sys.problem;
  number_unknowns(model, p);
  const auto n = static_cast<Eigen::Index>(p.dof_node.size());
  sys.fixed_nodes = static_cast<long long>(model.nodes.size()) - n;
  if (n == 0)
    throw InputError(SourceMark{}, "fixed",
                     "every node is fixed; there are no unknowns to solve for");
  if (owned_rows) sys.owned_rows = owned_rows(n);

  PencilSink sink(p.node_dof, sys.owned_rows, n, phase);
  run_components(model, sink);
  check_emitted_finite(sink, model);
  sink.start_filling();
  run_components(model, sink);
  sys.entries = sink.k_.entries() + sink.m_.entries();
  p.K = sink.k_.finish();
  p.M = sink.m_.finish();
  p.mass_is_diagonal = p.M.nonZeros() <= n;
  sys.marks = std::move(sink.marks_);
  sys.asymmetry =
      std::max(owned_asymmetry(p.K, sys.owned_rows), owned_asymmetry(p.M, sys.owned_rows));
  if (sys.asymmetry > 1e-12)
    throw std::logic_error(fmt::format(
        "the assembled matrices are not symmetric (relative asymmetry {:.3g}); a component "
        "emitted unbalanced entries",
        sys.asymmetry));
  check_mass(sys, model.nodes);
  check_scale(sys, model);
  return sys;
}

}  // namespace chladni
