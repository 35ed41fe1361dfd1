#include "sweep_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "chladni/figure_outputs.hpp"
#include "chladni/sweep_outputs.hpp"
#include "chladni/sweep_plan.hpp"
#include "chladni/sweep_runner.hpp"
#include "chladni/sweep_tracks.hpp"
#include "process_group.hpp"

namespace chladni::cli {
namespace {

const SourceMark kCommandLine{"<command line>", 0, 0};

SweepPlan make_plan(Registry& registry, PluginLoader& plugins, const SweepArgs& args) {
  const LoadOptions opts = prepare_load(registry, plugins, args);
  std::vector<SweepAxis> over;
  DiagnosticList problems;
  for (const auto& o : args.over) {
    try {
      over.push_back(parse_over_option(o));
    } catch (const InputError& e) {
      problems.append(e.diagnostics());
    }
  }
  if (!problems.empty()) throw InputError(problems);
  std::optional<SweepCombine> combine;
  if (args.combine) combine = *args.combine == "zip" ? SweepCombine::Zip : SweepCombine::Grid;
  return plan_sweep(args.scenario, registry, opts, over, combine, [&](Scenario& sc) {
    if (args.figures) sc.output.figures = *args.figures;
    if (args.figure_size) sc.output.figure_size = *args.figure_size;
  });
}

// Under mpirun the points are spread over the processes, each solving its own alone; a backend
// that would spread every solve over them as well cannot take part.
void refuse_distributed_backend(const SweepPlan& plan, const Registry& registry,
                                const ProcessGroup& group) {
  if (group.size <= 1 || plan.points.empty()) return;
  const std::string& name = plan.points.front().scenario.solver.backend;
  if (registry.backend(name).distributed)
    throw InputError(kCommandLine, "--backend",
                     fmt::format("backend '{}' spreads each solve over the MPI processes, but "
                                 "`mpirun chladni sweep` spreads the points over them; use a "
                                 "serial backend (eigen, dense) or run the sweep without mpirun",
                                 name));
}

void print_plan(const SweepPlan& plan) {
  fmt::print("{}: {} ({})\n", plan.scenario_name,
             count_of(static_cast<long long>(plan.points.size()), "point"),
             plan.spec.combine == SweepCombine::Zip ? "zip" : "grid");
  for (const auto& p : plan.points)
    fmt::print("  point {:>4}  {}  -> {}\n", p.point.index + 1, p.label, p.dir);
}

int default_jobs(const ProcessGroup& group) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / group.size);
}

void report_failures(const SweepPlan& plan, const SweepRunOutcome& run) {
  for (std::size_t k = 0; k < run.points.size(); ++k)
    if (!run.points[k].error.empty())
      fmt::print(stderr, "chladni: sweep point {} ({}) failed: {}\n", k + 1, plan.points[k].label,
                 run.points[k].error);
}

// Tracking, sweep.csv, the figures and sweep.json, on the first process once every point is in.
void finish(const SweepPlan& plan, const SweepRunOutcome& run, const SweepArgs& args,
            const std::string& out) {
  const SweepTracks tracks = track_sweep(plan, out);
  write_sweep_csv(plan, tracks, out);
  const int size = args.figure_size.value_or(plan.points.front().scenario.output.figure_size);
  const int images = write_sweep_figures(plan, tracks, out, size);
  write_sweep_json(plan, run, &tracks, true, out);
  if (args.quiet) return;
  const auto n = [](auto count) { return static_cast<long long>(count); };
  fmt::print("{}: {} ({} computed, {} resumed) in {:.2f} s; {}, {}, {} entering the window; {}\n",
             plan.scenario_name, count_of(n(plan.points.size()), "point"), run.computed,
             run.resumed, run.seconds, count_of(n(tracks.tracks), "track"),
             count_of(n(tracks.low_matches), "low-confidence match", "low-confidence matches"),
             count_of(n(tracks.new_tracks), "mode"), count_of(images, "sweep figure"));
  fmt::print("results: {}/sweep.csv, {}/index.html\n", out, out);
}

int run(Registry& registry, PluginLoader& plugins, const SweepArgs& args, SweepProcesses& procs) {
  const ProcessGroup& group = procs.group();
  const SweepPlan plan = make_plan(registry, plugins, args);
  refuse_distributed_backend(plan, registry, group);
  if (args.dry_run) {
    if (group.rank == 0) print_plan(plan);
    return kOk;
  }
  const std::string out = args.out.empty() ? "out/" + plan.scenario_name + "_sweep" : args.out;
  SweepRunOptions options;
  options.out_dir = out;
  options.figures = make_figure_maker();
  options.jobs = args.jobs.value_or(default_jobs(group));
  const BackendEntry& backend = registry.backend(plan.points.front().scenario.solver.backend);
  if (!backend.thread_safe && options.jobs > 1) {
    if (group.rank == 0 && !args.quiet)
      fmt::print(stderr,
                 "note: backend '{}' cannot solve in several threads at once; the points "
                 "run one at a time (use mpirun to spread them over processes)\n",
                 backend.name);
    options.jobs = 1;
  }
  options.reuse = !args.no_reuse;
  options.group = group;
  options.progress = args.quiet ? nullptr : &std::cerr;
  options.progress_is_terminal = ::isatty(STDERR_FILENO) == 1;
  const SweepRunOutcome result = run_sweep_points(plan, registry, options);
  report_failures(plan, result);
  if (group.rank != 0) return result.failed ? kNotConverged : kOk;
  if (result.failed) {
    write_sweep_json(plan, result, nullptr, false, out);
    fmt::print(stderr,
               "chladni: {} of {} points failed; sweep.csv was not written. Rerunning the same "
               "command computes only the missing points.\n",
               result.failed, plan.points.size());
    return kNotConverged;
  }
  finish(plan, result, args, out);
  if (result.not_converged) {
    fmt::print(stderr, "chladni: {} points did not converge (marked in their summary.json)\n",
               result.not_converged);
    return kNotConverged;
  }
  return kOk;
}

}  // namespace

int sweep_command(Registry& registry, PluginLoader& plugins, const SweepArgs& args) {
  std::optional<SweepProcesses> procs;
  try {
    procs.emplace();
  } catch (const std::exception& e) {
    fmt::print(stderr, "chladni: {}\n", e.what());
    return kInputError;
  }
  const bool first = procs->group().rank == 0;
  int code = kOk;
  try {
    return run(registry, plugins, args, *procs);
  } catch (const InputError& e) {
    if (first) print_errors(e);  // every process found the same problems; one report is enough
    return kInputError;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "chladni: {}\n", e.what());
    code = kOutputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chladni: internal error: {}\n", e.what());
    code = kInternalError;
  }
  // One process failed where the others may wait for it.
  if (procs->group().size > 1) procs->abort(code);
  return code;
}

}  // namespace chladni::cli
