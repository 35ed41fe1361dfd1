#include "sweep_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "chladni/sweep_study.hpp"
#include "process_group.hpp"

namespace chladni::cli {
namespace {

SweepRequest request_of(const SweepArgs& args, const ProcessGroup& group) {
  SweepRequest r;
  r.scenario = args;
  r.over = args.over;
  if (args.combine) r.combine = *args.combine == "zip" ? SweepCombine::Zip : SweepCombine::Grid;
  r.out_dir = args.out;
  r.jobs = args.jobs;
  r.reuse = !args.no_reuse;
  r.dry_run = args.dry_run;
  r.group = group;
  r.progress = args.quiet ? nullptr : &std::cerr;
  r.progress_is_terminal = ::isatty(STDERR_FILENO) == 1;
  r.notes = group.rank == 0 && !args.quiet ? &std::cerr : nullptr;
  return r;
}

void print_plan(const SweepPlan& plan) {
  fmt::print("{}: {} ({})\n", plan.scenario_name,
             count_of(static_cast<long long>(plan.points.size()), "point"),
             plan.spec.combine == SweepCombine::Zip ? "zip" : "grid");
  for (const auto& p : plan.points)
    fmt::print("  point {:>4}  {}  -> {}\n", p.point.index + 1, p.label, p.dir);
}

void report_failures(const SweepStudyOutcome& s) {
  for (std::size_t k = 0; k < s.run.points.size(); ++k)
    if (!s.run.points[k].error.empty())
      fmt::print(stderr, "chladni: sweep point {} ({}) failed: {}\n", k + 1, s.plan.points[k].label,
                 s.run.points[k].error);
}

void print_summary(const SweepStudyOutcome& s, const std::string& out) {
  const auto n = [](auto count) { return static_cast<long long>(count); };
  const SweepTracks& tracks = *s.tracks;
  fmt::print("{}: {} ({} computed, {} resumed) in {:.2f} s; {}, {}, {} entering the window; {}\n",
             s.plan.scenario_name, count_of(n(s.plan.points.size()), "point"), s.run.computed,
             s.run.resumed, s.run.seconds, count_of(n(tracks.tracks), "track"),
             count_of(n(tracks.low_matches), "low-confidence match", "low-confidence matches"),
             count_of(n(tracks.new_tracks), "mode"), count_of(s.images, "sweep figure"));
  if (tracks.low_matches > 0)
    fmt::print(
        "note: a low-confidence match follows a mode from one point to the next with a MAC "
        "below sweep.low_mac ({}): the shape changed along the step (a large step, modes "
        "veering or crossing), so that track may have jumped. Those rows read match=low in "
        "sweep.csv; the MAC matrices in index.html show each step. Smaller steps follow the "
        "modes more surely (docs/sweeps.md)\n",
        s.plan.spec.low_mac);
  if (auto note = result_dir_note(out, s.plan.scenario_name, "_sweep"))
    fmt::print(stderr, "note: {}\n", *note);
  fmt::print("results: {}/sweep.csv, {}/index.html\n", s.out_dir, s.out_dir);
}

// What the sweep says once it ran, and how it ends.
int sweep_exit(const SweepStudyOutcome& s, const SweepArgs& args, const ProcessGroup& group) {
  report_failures(s);
  if (group.rank != 0) return s.run.failed ? kNotConverged : kOk;
  if (s.run.failed) {
    fmt::print(stderr,
               "chladni: {} of {} points failed; sweep.csv was not written. Rerunning the same "
               "command computes only the missing points.\n",
               s.run.failed, s.plan.points.size());
    return kNotConverged;
  }
  if (!args.quiet) print_summary(s, args.out);
  if (s.run.not_converged) {
    fmt::print(stderr, "chladni: {} points did not converge (marked in their summary.json)\n",
               s.run.not_converged);
    return kNotConverged;
  }
  return kOk;
}

}  // namespace

int sweep_command(Registry& registry, PluginLoader& plugins, const SweepArgs& args) {
  std::optional<SweepProcesses> procs;
  const int started = exit_code_of([&]() -> int {
    procs.emplace();
    return kOk;
  });
  if (started != kOk) return kInputError;  // an MPI launch that cannot be served
  const ProcessGroup& group = procs->group();
  FailureReport report;
  report.print_input_errors = group.rank == 0;  // every process found the same problems
  // One process failed where the others may wait for it.
  report.on_failure = [&](int code) {
    if (group.size > 1) procs->abort(code);
  };
  return exit_code_of(
      [&]() -> int {
        const SweepStudyOutcome s = run_sweep(registry, plugins, request_of(args, group));
        if (!s.ran) {
          if (group.rank == 0) print_plan(s.plan);
          return kOk;
        }
        return sweep_exit(s, args, group);
      },
      report);
}

}  // namespace chladni::cli
