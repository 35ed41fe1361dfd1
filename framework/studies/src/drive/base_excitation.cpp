#include "chladni/base_excitation.hpp"

#include <fmt/format.h>

#include <cmath>

namespace chladni {
namespace {

const SourceMark kBase{"<drive>", 0, 0};

// Keeps, of every entry a component emits, the free rows' sums against a vector u over all nodes:
// (K u)_f and (M u)_f. With u = 1 on the base and 0 elsewhere these are K_fc 1_c and M_fc 1_c.
class CouplingSink final : public AssemblySink {
 public:
  CouplingSink(const std::vector<long long>& node_dof, const Eigen::VectorXd& u)
      : node_dof_(node_dof), u_(u), k(Eigen::VectorXd::Zero(unknowns())), m(k) {}
  void add_stiffness(NodeId r, NodeId c, double v) override { add(k, r, c, v); }
  void add_mass(NodeId r, NodeId c, double v) override { add(m, r, c, v); }
  void mark_node(NodeId, std::string_view) override {}

 private:
  Eigen::Index unknowns() const {
    long long n = 0;
    for (long long d : node_dof_) n += d >= 0 ? 1 : 0;
    return static_cast<Eigen::Index>(n);
  }
  void add(Eigen::VectorXd& to, NodeId r, NodeId c, double v) {
    const long long row = node_dof_[static_cast<std::size_t>(r)];
    if (row >= 0) to[static_cast<Eigen::Index>(row)] += v * u_[c];
  }
  const std::vector<long long>& node_dof_;
  const Eigen::VectorXd& u_;

 public:
  Eigen::VectorXd k, m;
};

CouplingSink run_with(const Model& model, const GeneralizedProblem& p, const Eigen::VectorXd& u) {
  CouplingSink sink(p.node_dof, u);
  for (const auto& c : model.components) c->assemble(model.nodes, sink);
  return sink;
}

std::vector<NodeId> base_nodes(const BaseExcitation& base, const Model& model,
                               const GeneralizedProblem& p) {
  std::vector<NodeId> out;
  const auto fixed = [&](NodeId id) { return p.node_dof[static_cast<std::size_t>(id)] < 0; };
  if (base.nodes) {
    for (NodeId id : model.nodes.resolve(*base.nodes)) {
      if (!fixed(id))
        throw InputError(kBase, "drive.base.nodes",
                         fmt::format("{} (node {}) is not fixed: a base excitation moves "
                                     "supports, so every node of the set must be held",
                                     model.nodes.describe(id), id + 1));
      out.push_back(id);
    }
  } else {
    for (NodeId id = 0; id < static_cast<NodeId>(p.node_dof.size()); ++id)
      if (fixed(id)) out.push_back(id);
  }
  if (out.empty())
    throw InputError(kBase, base.nodes ? "drive.base.nodes" : "drive.base",
                     "no fixed node to move: a base excitation moves the supports (fixed nodes, "
                     "`fixed:` or a component's fixed edges); this structure has none");
  return out;
}

}  // namespace

BaseCoupling couple_base(const BaseExcitation& base, const Model& model,
                         const GeneralizedProblem& p) {
  BaseCoupling out;
  out.amplitude = base.amplitude;
  out.nodes = base_nodes(base, model, p);
  const auto n = static_cast<Eigen::Index>(p.node_dof.size());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (NodeId id : out.nodes) u[id] = 1;
  const CouplingSink on_base = run_with(model, p, u);
  out.stiffness = on_base.k;
  out.mass = on_base.m;
  // Every node moved by 1 (u = 1 on free and fixed nodes alike): the free rows of K·1, which
  // vanish for a structure whose rigid translation carries no strain, and of M·1.
  const CouplingSink all = run_with(model, p, Eigen::VectorXd::Ones(n));
  out.node_mass = all.m;
  const double scale = p.K.diagonal().cwiseAbs().maxCoeff();
  out.rigid_defect = scale > 0 ? all.k.cwiseAbs().maxCoeff() / scale : 0.0;
  out.where = fmt::format("base motion of {} fixed node(s), amplitude {:g} m", out.nodes.size(),
                          out.amplitude);
  return out;
}

}  // namespace chladni
