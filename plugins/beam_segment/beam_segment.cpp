// The bending energy ½∫EI (z'')² dx, with z'' taken by the [1 -2 1]/h² central difference at
// each node and summed with spacing h, gives K = Σ EI/h³ · c cᵀ; with M = μh per node, M⁻¹K is
// the seed's §4 matrix EI/(μh⁴)·[1 -4 6 -4 1]. The end conditions, with the ghost nodes of the
// seed eliminated, become:
//  - clamped: the support (z = 0) is one spacing beyond the end node; the ghost mirrors the end
//    node (z' = 0), so the curvature at the support is 2 z_end/h². It enters with half weight (the
//    support is the end of the integration interval), adding 2 EI/h³ to K_end,end: row 7 -4 1.
//  - pinned: the support is one spacing beyond the end node and z'' = 0 there (antisymmetric
//    ghost), so the support adds no curvature element: row 5 -4 1.
//  - free: the end node is the tip, where z'' = 0, so no element is centred on it; the tip carries
//    half a node's mass (it has half a cell). M⁻¹K then has the seed's rows [1 -4 5 -2], [2 -4 2].
#include "beam_segment/beam_segment.hpp"

#include <fmt/format.h>

#include <array>

namespace chladni {
namespace {

enum class End { Clamped, Pinned, Free };

End parse_end(const std::string& s) {
  if (s == "clamped") return End::Clamped;
  if (s == "pinned") return End::Pinned;
  return End::Free;
}

// EI, or E·I when the modulus and the second moment are given apart.
double bending_stiffness(const ParamSet& p) {
  const bool e = p.given("E"), i = p.given("I");
  if (e != i) p.fail(e ? "E" : "I", "give E [Pa] and I [m⁴] together (EI = E·I), or EI alone");
  if (!e) return p.real("EI");
  if (p.given("EI")) p.fail("EI", "give EI or E and I, not both");
  return p.real("E") * p.real("I");
}

// The spacing h, or length / (the intervals from support to support): a clamped or pinned end's
// support lies one spacing beyond its end node, a free end is the tip itself (docs/physics.md),
// so a cantilever of n nodes has h = L/n, a beam held at both ends h = L/(n+1).
double spacing(const ParamSet& p, long long n, End left, End right) {
  if (!p.given("length")) return p.real("h");
  if (p.given("h")) p.fail("h", "give h (the node spacing) or length, not both");
  const long long intervals = (n - 1) + (left != End::Free) + (right != End::Free);
  return p.real("length") / static_cast<double>(intervals);
}

class BeamSegment final : public Component {
 public:
  explicit BeamSegment(const ParamSet& p)
      : name_(p.owner()),
        n_(p.integer("n")),
        ei_(bending_stiffness(p)),
        mu_(p.real("mu")),
        left_(parse_end(p.string("left"))),
        right_(parse_end(p.string("right"))),
        h_(spacing(p, n_, left_, right_)) {}

  void declare_nodes(NodeModel& model) override { model.add_chain(name_, n_, h_); }

  void assemble(const NodeModel& model, AssemblySink& sink) const override {
    const auto& nodes = model.find_group(name_)->nodes;
    const double w = ei_ / (h_ * h_ * h_);
    for (long long k = 0; k < n_; ++k)
      if (!is_free_tip(k)) add_curvature_element(nodes, k, w, sink);
    if (left_ == End::Clamped) sink.add_stiffness(nodes.front(), nodes.front(), 0.5 * 4 * w);
    if (right_ == End::Clamped) sink.add_stiffness(nodes.back(), nodes.back(), 0.5 * 4 * w);
    for (long long k = 0; k < n_; ++k)
      sink.add_lumped_mass(nodes[k], is_free_tip(k) ? 0.5 * mu_ * h_ : mu_ * h_);
  }

 private:
  bool is_free_tip(long long k) const {
    return (k == 0 && left_ == End::Free) || (k == n_ - 1 && right_ == End::Free);
  }

  // The curvature [1 -2 1] centred on node k; a neighbour beyond the chain is a support (z = 0)
  // and drops out. It is never a free tip's missing neighbour: no element is centred on a tip.
  void add_curvature_element(const std::vector<NodeId>& nodes, long long k, double w,
                             AssemblySink& sink) const {
    std::vector<NodeId> ids;
    std::vector<double> c;
    const std::array<double, 3> stencil{1, -2, 1};
    for (int o = -1; o <= 1; ++o)
      if (k + o >= 0 && k + o < n_) {
        ids.push_back(nodes[k + o]);
        c.push_back(stencil[o + 1]);
      }
    std::vector<double> local(ids.size() * ids.size());
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = 0; b < ids.size(); ++b) local[a * ids.size() + b] = w * c[a] * c[b];
    sink.add_stiffness_element(ids, local);
  }

  std::string name_;
  long long n_;
  double ei_, mu_;
  End left_, right_;
  double h_;
};

ParamSchema beam_schema() {
  ParamSchema s;
  s.integer("n", "number of nodes; node 1 lies one spacing from a clamped or pinned support")
      .at_least(3);
  s.real("EI", "bending stiffness E·I [N m²]").positive().otherwise(1.0);
  s.real("E", "elastic modulus [Pa], with I instead of EI").positive().optional();
  s.real("I", "second moment of area [m⁴], with E instead of EI").positive().optional();
  s.real("mu", "mass per unit length μ [kg/m]").positive().otherwise(1.0);
  s.real("h", "node spacing h [m] (seed: h = L/n for a cantilever)").positive().otherwise(1.0);
  s.real("length",
         "beam length L [m] from support to support (or tip), instead of h: h = L/n for a "
         "cantilever, L/(n+1) held at both ends, L/(n-1) free at both")
      .positive()
      .optional();
  s.choice("left", {"clamped", "pinned", "free"}, "left end condition")
      .otherwise(std::string("clamped"));
  s.choice("right", {"clamped", "pinned", "free"}, "right end condition")
      .otherwise(std::string("free"));
  return s;
}

}  // namespace

ComponentEntry beam_segment_entry() {
  return {"beam_segment", "central-difference Euler-Bernoulli beam on its own chain (seed §4)",
          beam_schema(), [](const ParamSet& p) { return std::make_unique<BeamSegment>(p); }};
}

}  // namespace chladni
