#include "commands.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "chladni/assembler.hpp"
#include "chladni/figure_outputs.hpp"
#include "chladni/model.hpp"
#include "chladni/resource_guard.hpp"
#include "chladni/run_pipeline.hpp"
#include "chladni/scenario_loader.hpp"
#include "chladni/study_sections.hpp"
#include "process_group.hpp"
#include "terminal_progress.hpp"

namespace chladni::cli {

const std::vector<std::pair<std::string, std::string>>& figure_choices() {
  static const std::vector<std::pair<std::string, std::string>> choices{
      {"none", "no figures"},
      {"chladni", "Chladni figures, line and ring plots, the gallery; the default"},
      {"all", "also surfaces and animations"}};
  return choices;
}

std::string count_of(long long n, const std::string& noun, const std::string& many) {
  return fmt::format("{} {}", n, n == 1 ? noun : (many.empty() ? noun + "s" : many));
}

void print_errors(const InputError& e) {
  fmt::print(stderr, "{}", e.diagnostics().format());
  const auto n = e.diagnostics().size();
  fmt::print(stderr, "{} error{}; nothing was run.\n", n, n == 1 ? "" : "s");
}

namespace {

Scenario load(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args) {
  return load_scenario(args.scenario, registry, prepare_load(registry, plugins, args));
}

void print_table(const RunOutcome& out) {
  fmt::print("{:>5} {:>22} {:>16} {:>8} {:>5} {:>10}\n", "mode", "eigenvalue", "frequency_hz",
             "cluster", "mult", "residual");
  for (std::size_t k = 0; k < out.modal.modes.size(); ++k) {
    const ModeInfo& m = out.modal.modes[k];
    fmt::print("{:>5} {:>22.15g} {:>16.8g} {:>8} {:>5} {:>10.2e}{}\n", k + 1, m.eigenvalue,
               m.frequency_hz, m.cluster, m.multiplicity, m.residual,
               m.zero_mode ? "  zero mode" : "");
  }
}

// How far the modes that did come back are from being eigenpairs.
std::string residual_summary(const ModalResult& modal) {
  if (modal.modes.empty()) return "no mode came back";
  double worst = 0;
  for (const auto& m : modal.modes) worst = std::max(worst, m.residual);
  return fmt::format("{} came back, largest residual {:.2e}",
                     count_of(static_cast<long long>(modal.modes.size()), "mode"), worst);
}

void print_times(const RunOutcome& out) {
  const auto& t = out.times;
  const std::string meshing = t.meshing > 0 ? fmt::format(" (meshing {:.3f})", t.meshing) : "";
  fmt::print(
      "time [s]: build {:.3f}{}, assembly {:.3f}, factorization {:.3f}, iteration {:.3f}, "
      "output {:.3f}, figures {:.3f}, total {:.3f}\n",
      t.build, meshing, t.assembly, t.factorization, t.iteration, t.output, t.figures, t.total);
}

// One line on the proof that no mode is missing (completeness.hpp), or why there is none.
void print_completeness(const ModalResult& modal) {
  const CompletenessReport& c = modal.completeness;
  const double hz = std::sqrt(std::max(c.shift, 0.0)) / (2 * std::numbers::pi);
  if (c.status == "verified")
    fmt::print(
        "completeness: verified: {} eigenvalues below {:.6g} Hz (σ = {:.6g}) by the inertia "
        "of K − σM, every one found ({}, {:.3f} s){}\n",
        c.count_below_shift, hz, c.shift, c.counter, c.seconds,
        c.note.empty() ? "" : "; " + c.note);
  else if (c.status == "failed")
    fmt::print("completeness: FAILED: {} eigenvalues below {:.6g} Hz by inertia, {} found\n",
               c.count_below_shift, hz, c.reported_below_shift);
  else
    fmt::print("completeness: not verified ({})\n", c.note);
}

// Everything a successful run prints on stdout (-q prints none of it).
void print_report(const RunOutcome& out, const std::string& dir) {
  print_table(out);
  print_times(out);
  print_completeness(out.modal);
  if (out.modal.cluster_cut)
    fmt::print(
        "note: the last cluster may continue beyond mode {}; ask for more modes to see "
        "its full multiplicity\n",
        out.modal.modes.size());
  if (!out.replaced.empty())
    fmt::print("note: replaced {}, which held the result of {}\n", dir, out.replaced);
  if (out.written) fmt::print("results: {}\n", dir);
}

}  // namespace

namespace {

const SourceMark kCommandLine{"<command line>", 0, 0};

// The backend's module, if one provides it, is opened before the scenario is loaded, which checks
// `solver.options` against the backend's schema. An unknown name is left to the loader, whose
// message lists every backend, those of modules not opened included.
void open_chosen_backend(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args) {
  std::optional<BackendChoice> choice;
  if (args.backend)
    choice = BackendChoice{*args.backend, kCommandLine};
  else
    choice = scenario_backend(args.scenario);
  if (!choice) return;
  try {
    plugins.open_backend_module(choice->name, registry);
  } catch (const PluginError& e) {
    throw InputError(choice->mark, args.backend ? "--backend" : "solver.backend", e.what());
  }
}

// The same for node sources: a module's node source (the gmsh `mesh`) is opened only when a
// scenario's `nodes:` name it, so a lattice run never loads gmsh.
void open_chosen_node_sources(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args) {
  for (const auto& choice : scenario_node_source_types(args.scenario)) {
    try {
      plugins.open_node_source_module(choice.name, registry);
    } catch (const PluginError& e) {
      throw InputError(choice.mark, "nodes", e.what());
    }
  }
}

}  // namespace

LoadOptions prepare_load(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args) {
  plugins.load_references(scenario_plugins(args.scenario), registry);
  open_chosen_backend(registry, plugins, args);
  open_chosen_node_sources(registry, plugins, args);
  LoadOptions opts = with_study_sections();
  for (const auto& s : args.set) opts.set.push_back(parse_set_option(s));
  opts.backend = args.backend;
  opts.modes = args.modes;
  opts.max_frequency_hz = args.max_frequency_hz;
  opts.basis = args.basis;
  return opts;
}

int run_command(Registry& registry, PluginLoader& plugins, const RunArgs& args) {
  try {
    Scenario scenario = load(registry, plugins, args);
    if (args.figures) scenario.output.figures = *args.figures;
    if (args.figure_size) scenario.output.figure_size = *args.figure_size;
    scenario.solver.request.backend_arguments = args.backend_arguments;
    RunOptions opts;
    opts.out_dir = args.out.empty() ? "out/" + scenario.name : args.out;
    opts.figures = make_figure_maker({args.animate});
    opts.launch_rank = launcher_rank();
    // Only the process that reports shows progress (rank 0 under mpirun).
    const auto progress = make_progress(args.progress, args.quiet || opts.launch_rank > 0);
    opts.progress = progress.get();
    std::ostream silent(nullptr);
    const RunOutcome out = run_scenario(scenario, registry, opts, args.quiet ? silent : std::cout);
    // Under mpirun, one process prints and writes; the others only say how they ended.
    if (!out.reports) return out.converged ? kOk : kNotConverged;
    if (!args.quiet) print_report(out, opts.out_dir);
    if (out.modal.solver.status == SolveStatus::Failed) {
      fmt::print(stderr, "chladni: the solve failed: {}; nothing was written\n",
                 out.modal.solver.message);
      return kNotConverged;
    }
    if (!out.converged) {
      fmt::print(stderr,
                 "chladni: the solver did not converge: {}; {} (results are marked "
                 "'not_converged' in {}/summary.json)\n",
                 out.modal.solver.message, residual_summary(out.modal), opts.out_dir);
      return kNotConverged;
    }
    return kOk;
  } catch (const InputError& e) {
    print_errors(e);
    return kInputError;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "chladni: {}\n", e.what());
    return kOutputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chladni: internal error: {}\n", e.what());
    return kInternalError;
  }
}

int check_command(Registry& registry, PluginLoader& plugins, const ScenarioArgs& args) {
  try {
    const Scenario scenario = load(registry, plugins, args);
    const auto backend = registry.backend(scenario.solver.backend).factory();
    const auto memory = available_memory_bytes();
    const BackendInUse in_use{*backend, scenario.solver.backend, scenario.solver.request};
    check_resources(scenario_size(scenario, registry), in_use, scenario, registry, memory);
    const Model model = build_model(scenario, registry, node_limit());
    check_resources(model_size(model), in_use, scenario, registry, memory);
    const AssembledSystem system = assemble_scenario(scenario, model);
    const auto n = system.problem.unknowns();
    if (scenario.solver.request.modes > n)
      throw InputError(SourceMark{scenario.file, 0, 0}, "solver.modes",
                       fmt::format("{} modes asked, but the problem has only {} unknowns",
                                   scenario.solver.request.modes, n));
    if (!args.quiet)
      fmt::print("{}: OK: {}, {}, {}, {} with backend '{}'\n", args.scenario,
                 count_of(static_cast<long long>(scenario.components.size()), "component"),
                 count_of(static_cast<long long>(model.nodes.size()), "node"),
                 count_of(n, "unknown"), count_of(scenario.solver.request.modes, "mode"),
                 scenario.solver.backend);
    return kOk;
  } catch (const InputError& e) {
    print_errors(e);
    return kInputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chladni: internal error: {}\n", e.what());
    return kInternalError;
  }
}

namespace {

nlohmann::json schema_json(const ParamSchema& schema) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : schema.specs())
    params.push_back({{"name", p.name},
                      {"type", std::string(type_name(p.type))},
                      {"required", p.required},
                      {"default", p.default_value ? format_value(*p.default_value) : ""},
                      {"range", p.range_text()},
                      {"doc", p.doc}});
  return params;
}

void print_schema(const ParamSchema& schema) {
  for (const auto& p : schema.specs()) {
    const std::string def = p.default_value ? "default " + format_value(*p.default_value)
                            : p.required    ? "required"
                                            : "optional";
    const std::string range = p.range_text();
    fmt::print("    {:<14} {:<9} {:<22} {:<18} {}\n", p.name, type_name(p.type), def, range, p.doc);
  }
  if (schema.allows_extra_keys())
    fmt::print("    (other keys are passed through to the backend)\n");
}

nlohmann::json plugins_json(const PluginLoader& plugins) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : plugins.loaded())
    list.push_back({{"file", p.file},
                    {"name", p.name},
                    {"version", p.version},
                    {"components", p.components},
                    {"backends", p.backends},
                    {"writers", p.writers},
                    {"node_sources", p.node_sources}});
  return list;
}

// Where an entry comes from, as `chladni list` shows it: built-in, a plugin's file, or
// "module <file>" for a run-time module's.
std::string origin_label(const std::string& origin, const PluginLoader& plugins) {
  for (const auto& p : plugins.loaded())
    if (p.module && p.file == origin) return "module " + origin;
  return origin;
}

void print_plugins(const PluginLoader& plugins) {
  if (plugins.loaded().empty()) return;
  fmt::print("\nPlugins:\n");
  for (const auto& p : plugins.loaded())
    fmt::print(
        "  {} {} [{}]: {} component(s), {} node source(s), {} backend(s), {} output "
        "writer(s)\n",
        p.name, p.version, origin_label(p.file, plugins), p.components, p.node_sources, p.backends,
        p.writers);
}

}  // namespace

int list_command(Registry& registry, PluginLoader& plugins, bool json) {
  // A module that cannot be opened (a library missing at run time) costs its backend, not the
  // list.
  for (const auto& failure : plugins.open_all_modules(registry))
    fmt::print(stderr, "chladni: {}; its backend is not listed\n", failure);
  if (json) {
    nlohmann::json out{{"components", nlohmann::json::array()},
                       {"backends", nlohmann::json::array()},
                       {"writers", nlohmann::json::array()},
                       {"node_sources", nlohmann::json::array()},
                       {"plugins", plugins_json(plugins)}};
    for (const auto& n : registry.node_sources())
      out["node_sources"].push_back({{"name", n.name},
                                     {"description", n.description},
                                     {"origin", n.origin},
                                     {"parameters", schema_json(n.schema)}});
    for (const auto& c : registry.components())
      out["components"].push_back({{"name", c.name},
                                   {"description", c.description},
                                   {"origin", c.origin},
                                   {"parameters", schema_json(c.schema)}});
    for (const auto& b : registry.backends())
      out["backends"].push_back({{"name", b.name},
                                 {"aliases", b.aliases},
                                 {"description", b.description},
                                 {"origin", b.origin},
                                 {"options", schema_json(b.schema)}});
    for (const auto& w : registry.writers())
      out["writers"].push_back({{"name", w.name},
                                {"description", w.description},
                                {"origin", w.origin},
                                {"parameters", schema_json(w.schema)}});
    fmt::print("{}\n", out.dump(2));
    return kOk;
  }
  fmt::print("Node sources (nodes: {{NAME: {{type: ...}}}}):\n");
  for (const auto& n : registry.node_sources()) {
    fmt::print("  {} [{}]\n    {}\n", n.name, origin_label(n.origin, plugins), n.description);
    print_schema(n.schema);
  }
  fmt::print("\nComponents:\n");
  for (const auto& c : registry.components()) {
    fmt::print("  {} [{}]\n    {}\n", c.name, origin_label(c.origin, plugins), c.description);
    print_schema(c.schema);
  }
  fmt::print("\nBackends (solver.backend or --backend; options under solver.options):\n");
  const BackendEntry* default_backend = registry.find_backend(registry.default_backend_name());
  for (const auto& b : registry.backends()) {
    std::vector<std::string> notes;
    if (&b == default_backend) notes.emplace_back("default");
    if (!b.aliases.empty()) notes.push_back(fmt::format("alias: {}", fmt::join(b.aliases, ", ")));
    fmt::print("  {} [{}]{}\n    {}\n", b.name, origin_label(b.origin, plugins),
               notes.empty() ? "" : fmt::format(" ({})", fmt::join(notes, "; ")), b.description);
    print_schema(b.schema);
  }
  if (!registry.writers().empty()) {
    fmt::print("\nOutput writers (output.writers):\n");
    for (const auto& w : registry.writers()) {
      fmt::print("  {} [{}]\n    {}\n", w.name, origin_label(w.origin, plugins), w.description);
      print_schema(w.schema);
    }
  }
  print_plugins(plugins);
  return kOk;
}

}  // namespace chladni::cli
