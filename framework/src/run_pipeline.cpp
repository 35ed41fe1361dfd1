#include "chladni/run_pipeline.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "chladni/output_directory.hpp"
#include "chladni/result_writers.hpp"

namespace chladni {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::NotConverged: return "not_converged";
    case SolveStatus::Failed: return "failed";
  }
  return "?";
}

nlohmann::json summary_json(const Scenario& sc, const RunOutcome& out) {
  using nlohmann::json;
  json params = json::object(), overridden = json::array();
  for (const auto& p : sc.parameters) {
    params[p.name] = p.value;
    if (p.overridden) overridden.push_back(p.name);
  }
  json options = json::object();
  for (const auto& [k, v] : sc.solver.request.options.as_strings()) options[k] = v;
  const ModalResult& m = out.modal;
  double max_res = 0;
  json modes = json::array();
  for (std::size_t k = 0; k < m.modes.size(); ++k) {
    const ModeInfo& i = m.modes[k];
    max_res = std::max(max_res, i.residual);
    modes.push_back({{"mode", k + 1}, {"eigenvalue", i.eigenvalue}, {"frequency_hz", i.frequency_hz},
                     {"cluster", i.cluster}, {"multiplicity", i.multiplicity},
                     {"residual", i.residual}, {"zero_mode", i.zero_mode}});
  }
  const auto& t = out.times;
  return json{
      {"chladni_version", CHLADNI_VERSION},
      {"scenario", {{"file", sc.file}, {"name", sc.name}, {"description", sc.description},
                    {"content_hash", sc.content_hash}}},
      {"parameters", params},
      {"overridden_parameters", overridden},
      {"backend", sc.solver.backend},
      {"backend_options", options},
      {"unknowns", out.unknowns},
      {"nodes", out.nodes},
      {"stiffness_nonzeros", out.nonzeros},
      {"modes_requested", sc.solver.request.modes},
      {"times_seconds", {{"build", t.build}, {"assembly", t.assembly},
                         {"factorization", t.factorization}, {"iteration", t.iteration},
                         {"output", t.output}, {"figures", t.figures}, {"total", t.total}}},
      {"convergence", {{"status", status_name(m.solver.status)}, {"converged", m.solver.converged},
                       {"iterations", m.solver.iterations}, {"operations", m.solver.operations},
                       {"shift", m.solver.shift}, {"max_residual", max_res},
                       {"message", m.solver.message}}},
      {"zero_modes", m.zero_modes},
      {"last_cluster_may_continue", m.cluster_cut},
      {"modes", modes}};
}

void write_results(const RunData& data, const RunOptions& opts, RunOutcome& out) {
  OutputDirectory dir(opts.out_dir);
  const std::string d = dir.staging().string();
  const auto t0 = Clock::now();
  write_eigenvalues_csv(out.modal, d + "/eigenvalues.csv");
  if (data.scenario.output.vtk) write_modes_vtu(data.model.nodes, data.system.problem, out.modal, d + "/modes.vtu");
  if (data.scenario.output.mode_csv) {
    std::filesystem::create_directory(d + "/modes");
    write_mode_csvs(data.model.nodes, data.system.problem, out.modal, d + "/modes");
  }
  out.times.output = since(t0);
  const auto t1 = Clock::now();
  if (opts.figures && data.scenario.output.figures != "none") opts.figures(data, d);
  out.times.figures = since(t1);
  out.times.total += out.times.output + out.times.figures;
  std::ofstream(d + "/summary.json") << summary_json(data.scenario, out).dump(2) << "\n";
  dir.commit();
}

}  // namespace

ModalResult solve_system(const AssembledSystem& system, const Scenario& scenario,
                         const Registry& registry) {
  const auto& problem = system.problem;
  const auto n = problem.unknowns();
  SolverRequest request = scenario.solver.request;
  if (request.modes > n)
    throw InputError(SourceMark{scenario.file, 0, 0}, "solver.modes",
                     fmt::format("{} modes asked, but the problem has only {} unknowns",
                                 request.modes, n));
  const int wanted = request.modes;
  // Two extra modes tell whether the last reported cluster of repeated eigenvalues is complete.
  request.modes = static_cast<int>(std::min<Eigen::Index>(wanted + 2, n));
  auto backend = registry.backend(scenario.solver.backend).factory();
  SolverResult solved = backend->solve(problem, request);
  return analyse_modes(problem, std::move(solved), scenario.solver, wanted);
}

RunOutcome run_scenario(const Scenario& scenario, const Registry& registry,
                        const RunOptions& options, std::ostream& log) {
  RunOutcome out;
  const auto start = Clock::now();
  Model model = build_model(scenario, registry);
  out.times.build = since(start);
  const auto t_asm = Clock::now();
  AssembledSystem system = assemble(model);
  out.times.assembly = since(t_asm);
  out.unknowns = system.problem.unknowns();
  out.nodes = static_cast<long long>(model.nodes.size());
  out.nonzeros = system.problem.K.nonZeros();
  fmt::print(log, "{}: {} nodes, {} unknowns, {} fixed, K has {} nonzeros\n", scenario.name,
             out.nodes, out.unknowns, system.fixed_nodes, out.nonzeros);
  out.modal = solve_system(system, scenario, registry);
  out.times.factorization = out.modal.solver.factorization_seconds;
  out.times.iteration = out.modal.solver.iteration_seconds;
  out.converged = out.modal.solver.status == SolveStatus::Converged;
  out.times.total = since(start);
  if (!options.out_dir.empty())
    write_results(RunData{scenario, model, system, out.modal}, options, out);
  return out;
}

}  // namespace chladni
