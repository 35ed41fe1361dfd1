// A spring of length b under force Fc pulls a displaced node back with Fc·z/b, so its stiffness
// is k = Fc/b (seed §5.2). Either k or the pair Fc, b is given.
#include "anchor_spring/anchor_spring.hpp"

namespace chladni {
namespace {

class AnchorSpring final : public Component {
 public:
  explicit AnchorSpring(const ParamSet& p) : at_(p.node_set("at")) {
    const bool has_k = p.has("k"), has_fc = p.has("Fc"), has_b = p.has("b");
    if (has_k && (has_fc || has_b)) p.fail("k", "give either k, or Fc and b, not both");
    if (!has_k && !(has_fc && has_b))
      p.fail(has_fc ? "Fc" : "at", "give the stiffness k, or both the force Fc and the length b");
    stiffness_ = has_k ? p.real("k") : p.real("Fc") / p.real("b");
  }

  void assemble(const NodeModel& model, AssemblySink& sink) const override {
    for (NodeId id : model.resolve(at_)) {
      sink.add_ground_spring(id, stiffness_);
      sink.mark_node(id, "spring");
    }
  }

 private:
  NodeSelection at_;
  double stiffness_ = 0;
};

ParamSchema anchor_schema() {
  ParamSchema s;
  s.node_set("at", "nodes held by a spring each: a set (sheet.corners), positions, or per_edge");
  s.real("k", "spring stiffness [N/m]").positive().optional();
  s.real("Fc", "spring force [N] (with b: k = Fc/b)").positive().optional();
  s.real("b", "spring length [m] (with Fc: k = Fc/b)").positive().optional();
  return s;
}

}  // namespace

ComponentEntry anchor_spring_entry() {
  return {"anchor_spring", "springs from chosen nodes to fixed points (seed §5.2, §6)",
          anchor_schema(), [](const ParamSet& p) { return std::make_unique<AnchorSpring>(p); }};
}

}  // namespace chladni
