// n masses m joined by springs under tension Fs and of length d, so each spring has stiffness
// Fs/d (seed §2.1). A fixed end is one more spring to a wall one spacing beyond the end node
// (row [-2 1]); a free end has none (row [1 -1], seed §2.3). K stays symmetric either way.
#include "string/string.hpp"

#include <fmt/format.h>

namespace chladni {
namespace {

class SpringString final : public Component {
 public:
  explicit SpringString(const ParamSet& p)
      : name_(p.owner()),
        n_(p.integer("n")),
        k_(p.real("Fs") / p.real("d")),
        mass_(p.real("m")),
        spacing_(p.real("d")),
        left_fixed_(p.string("left") == "fixed"),
        right_fixed_(p.string("right") == "fixed") {}

  void declare_nodes(NodeModel& model) override { model.add_chain(name_, n_, spacing_); }

  void assemble(const NodeModel& model, AssemblySink& sink) const override {
    const auto& nodes = model.find_group(name_)->nodes;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) sink.add_spring(nodes[i], nodes[i + 1], k_);
    for (NodeId id : nodes) sink.add_lumped_mass(id, mass_);
    // Both walls may pull on the same node when n = 1.
    if (left_fixed_) sink.add_ground_spring(nodes.front(), k_);
    if (right_fixed_) sink.add_ground_spring(nodes.back(), k_);
  }

 private:
  std::string name_;
  long long n_;
  double k_, mass_, spacing_;
  bool left_fixed_, right_fixed_;
};

ParamSchema string_schema() {
  ParamSchema s;
  s.integer("n", "number of masses (nodes of the chain)").at_least(1);
  s.real("Fs", "spring (tension) force Fs [N]; each spring has stiffness Fs/d")
      .positive()
      .otherwise(1.0);
  s.real("m", "mass of each node [kg]").positive().otherwise(1.0);
  s.real("d", "spring length d = L/(n+1) [m], also the node spacing").positive().otherwise(1.0);
  for (const char* end : {"left", "right"})
    s.choice(end, {"fixed", "free"},
             fmt::format("{} end: a spring to a wall one spacing beyond it, or free", end))
        .otherwise(std::string("fixed"));
  return s;
}

}  // namespace

ComponentEntry string_entry() {
  return {"string", "spring-mass string on its own chain of nodes (seed §2)", string_schema(),
          [](const ParamSet& p) { return std::make_unique<SpringString>(p); }};
}

}  // namespace chladni
