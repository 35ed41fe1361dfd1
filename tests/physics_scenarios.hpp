#pragma once
// Shared by the physics tests (string, beam, wire, reinforced fabric): load a scenario through
// the real loader, build, assemble and solve it with the scenario's backend, as `chladni run`
// does, without writing anything.
#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

#include "chladni/assembler.hpp"
#include "chladni/model.hpp"
#include "chladni/registry.hpp"
#include "chladni/run_pipeline.hpp"
#include "chladni/scenario_loader.hpp"
#include "chladni/study_sections.hpp"
#include "register_builtin.hpp"

namespace chladni::physics_test {

inline std::string seed_path(const std::string& stem) {
  return std::string(CHLADNI_SOURCE_DIR) + "/scenarios/seed/" + stem + ".yaml";
}

/// A loaded, built and assembled scenario, kept together because Model is referenced by name.
struct Built {
  Registry registry;
  Scenario scenario;
  Model model;
  AssembledSystem system;
};

inline Built build(const std::string& stem,
                   std::vector<std::pair<std::string, std::string>> set = {}, int modes = 0) {
  Built b;
  register_builtin(b.registry);
  LoadOptions opts;
  opts.set = std::move(set);
  if (modes > 0) opts.modes = modes;
  b.scenario = load_scenario(seed_path(stem), b.registry, with_study_sections(opts));
  b.model = build_model(b.scenario, b.registry);
  b.system = assemble(b.model);
  return b;
}

inline Built build_text(const std::string& text) {
  Built b;
  register_builtin(b.registry);
  b.scenario = load_scenario_text(text, "<test>", b.registry, with_study_sections());
  b.model = build_model(b.scenario, b.registry);
  b.system = assemble(b.model);
  return b;
}

inline ModalResult solve(const Built& b) {
  return solve_system(b.model, b.system, b.scenario, b.registry);
}

inline std::vector<double> eigenvalues(const ModalResult& r) {
  std::vector<double> out;
  for (const auto& m : r.modes) out.push_back(m.eigenvalue);
  return out;
}

inline Eigen::MatrixXd dense(const SparseMatrix& A) { return Eigen::MatrixXd(A); }

/// Smallest eigenvalue of K relative to ‖K‖ (dense; for small models only).
inline double smallest_relative_eigenvalue(const SparseMatrix& K) {
  const Eigen::MatrixXd Kd = dense(K);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Kd, Eigen::EigenvaluesOnly);
  return es.eigenvalues()(0) / Kd.cwiseAbs().colwise().sum().maxCoeff();
}

inline double asymmetry(const SparseMatrix& K) {
  const Eigen::MatrixXd Kd = dense(K);
  return (Kd - Kd.transpose()).cwiseAbs().maxCoeff() / Kd.cwiseAbs().maxCoeff();
}

}  // namespace chladni::physics_test
