// A closed wire has no ends, so every node carries a curvature element [1 -2 1] over itself and
// its two cyclic neighbours, with weight EI/h³ (the bending energy ½ Σ EI h κ², κ = Δ²z/h²).
// Summed, these give the seed's periodic rows EI/h³·[1 -4 6 -4 1] (§5.1); each node carries the
// mass μh of its cell, so M⁻¹K = c_w·A with c_w = EI/(μh⁴) (§5.2).
#include "closed_wire/closed_wire.hpp"

#include <fmt/format.h>

#include <cmath>

namespace chladni {
namespace {

class ClosedWire final : public Component {
 public:
  explicit ClosedWire(const ParamSet& p) : params_(p), name_(p.owner()), mu_(p.real("mu")) {
    ei_ = bending_stiffness(p);
    if (p.has("path") == p.has("n"))
      p.fail(p.has("n") ? "n" : "path",
             "give either n (the wire's own ring of nodes) or path (an existing closed node set)");
    if (p.has("path")) {
      if (!p.has("h")) p.fail("h", "a wire along a path needs the node spacing h");
      if (p.has("length")) p.fail("length", "length belongs to an own ring (n); a path has h");
      h_ = p.real("h");
    } else {
      ring_size_ = p.integer("n");
      spacing_of_own_ring(p);
    }
  }

  // A wire along a path owns no nodes; recording the path lets modes.vtu draw it.
  void declare_nodes(NodeModel& model) override {
    if (ring_size_ > 0)
      model.add_ring(name_, ring_size_, h_ * static_cast<double>(ring_size_));
    else
      model.add_path({name_, params_.node_set("path"), true});
  }

  void assemble(const NodeModel& model, AssemblySink& sink) const override {
    const std::vector<NodeId> ring = path_nodes(model);
    const std::size_t n = ring.size();
    const double w = ei_ / (h_ * h_ * h_);
    const double local[9] = {w, -2 * w, w, -2 * w, 4 * w, -2 * w, w, -2 * w, w};
    for (std::size_t k = 0; k < n; ++k) {
      const NodeId triple[3] = {ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]};
      sink.add_stiffness_element(triple, local);
      sink.add_lumped_mass(ring[k], mu_ * h_);
      sink.mark_node(ring[k], "wire");  // drawn by the figures that show the scene
    }
  }

 private:
  static double bending_stiffness(const ParamSet& p) {
    const bool has_ei = p.has("EI"), has_e = p.has("E"), has_i = p.has("I");
    if (has_ei && (has_e || has_i)) p.fail("EI", "give either EI, or E and I, not both");
    if (!has_ei && !(has_e && has_i))
      p.fail(has_e ? "I" : "EI", "give the bending stiffness EI, or both E and I");
    return has_ei ? p.real("EI") : p.real("E") * p.real("I");
  }

  // h and length describe the same ring; either one fixes the other, and both must agree.
  void spacing_of_own_ring(const ParamSet& p) {
    const double n = static_cast<double>(ring_size_);
    if (p.has("h") && p.has("length") &&
        std::abs(p.real("h") * n - p.real("length")) > 1e-12 * p.real("length"))
      p.fail("h",
             fmt::format("h = {} does not match length/n = {}", p.real("h"), p.real("length") / n));
    h_ = p.has("h") ? p.real("h") : (p.has("length") ? p.real("length") / n : 1.0);
  }

  std::vector<NodeId> path_nodes(const NodeModel& model) const {
    if (ring_size_ > 0) return model.find_group(name_)->nodes;
    std::vector<NodeId> ring = model.resolve(params_.node_set("path"));
    if (ring.size() < 3)
      params_.fail("path", fmt::format("a closed wire needs at least 3 nodes, the path has {}",
                                       ring.size()));
    return ring;
  }

  ParamSet params_;
  std::string name_;
  double mu_, ei_ = 0, h_ = 1;
  long long ring_size_ = 0;
};

ParamSchema wire_schema() {
  ParamSchema s;
  s.integer("n", "nodes of the wire's own ring (instead of path)").at_least(3).optional();
  s.real("length", "circumference of the own ring [m] (default n·h)").positive().optional();
  s.node_set("path", "an existing closed, ordered node set, e.g. sheet.boundary (instead of n)")
      .optional();
  s.real("EI", "bending stiffness E·I [N m²]").positive().optional();
  s.real("E", "elastic modulus [Pa] (with I)").positive().optional();
  s.real("I", "second moment of area [m⁴] (with E)").positive().optional();
  s.real("mu", "mass per unit length μ [kg/m]").positive();
  s.real("h", "node spacing [m]; default length/n for an own ring, required for a path")
      .positive()
      .optional();
  return s;
}

}  // namespace

ComponentEntry closed_wire_entry() {
  return {"closed_wire", "periodic beam along a closed ring of nodes (seed §5, §6)", wire_schema(),
          [](const ParamSet& p) { return std::make_unique<ClosedWire>(p); }};
}

}  // namespace chladni
