// Fixture plugin: a component (a spring k to ground and a mass m at every selected node, so
// every eigenvalue is k/m) and a backend (Eigen's dense generalized solver), as a user would
// write them.
#include <Eigen/Dense>

#include "chladni/plugin_api.hpp"
#include "chladni/registry.hpp"

namespace {

using namespace chladni;

class GroundSprings final : public Component {
 public:
  explicit GroundSprings(const ParamSet& p)
      : at_(p.node_set("at")), k_(p.real("k")), m_(p.real("m")) {}
  void assemble(const NodeModel& model, AssemblySink& sink) const override {
    for (NodeId id : model.resolve(at_)) {
      sink.add_ground_spring(id, k_);
      sink.add_lumped_mass(id, m_);
    }
  }

 private:
  NodeSelection at_;
  double k_, m_;
};

class DenseBackend final : public SolverBackend {
 public:
  SolverResult solve(const GeneralizedProblem& problem, const SolverRequest& request) override {
    const Eigen::MatrixXd K(problem.K), M(problem.M);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
    const Eigen::Index n = std::min<Eigen::Index>(request.modes, K.rows());
    SolverResult r;
    r.eigenvalues = eig.eigenvalues().head(n);
    r.vectors = eig.eigenvectors().leftCols(n);
    r.converged = static_cast<int>(n);
    r.status = SolveStatus::Converged;
    return r;
  }
};

ComponentEntry ground_springs_entry() {
  ParamSchema s;
  s.node_set("at", "nodes held by a spring and carrying a mass each");
  s.real("k", "spring stiffness [N/m]").positive().otherwise(4.0);
  s.real("m", "mass [kg]").positive().otherwise(1.0);
  return {"fixture_ground_springs", "springs to ground with a mass at each node", s,
          [](const ParamSet& p) { return std::make_unique<GroundSprings>(p); }};
}

BackendEntry dense_entry() {
  return {"fixture_dense", "dense generalized eigensolver from a plugin", ParamSchema{},
          [] { return std::make_unique<DenseBackend>(); }};
}

void register_fixture(Registry& registry) {
  registry.add_component(ground_springs_entry());
  registry.add_backend(dense_entry());
}

}  // namespace

CHLADNI_PLUGIN_ENTRY("fixture_good", "1.2.3", register_fixture)
