#pragma once
// The flow of `chladni sweep` (docs/sweeps.md): the plan (every point loaded and checked), the
// memory guard on every point before any runs, the points (sweep_runner.hpp) on the threads the
// sweep's policy gives them, then tracking, sweep.csv, the figures and sweep.json.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario_request.hpp"
#include "chladni/sweep_plan.hpp"
#include "chladni/sweep_runner.hpp"
#include "chladni/sweep_tracks.hpp"

namespace chladni {

struct SweepRequest {
  ScenarioRequest scenario;
  std::vector<std::string> over;        ///< --over NAME=VALUES, replacing the sweep.over axes
  std::optional<SweepCombine> combine;  ///< replaces sweep.combine
  std::string out_dir;                  ///< empty: out/<scenario name>_sweep
  std::optional<int> jobs;              ///< points at once on this process; empty: the policy's
  bool reuse = true;                  ///< keep each worker's backend and start from its last modes
  bool dry_run = false;               ///< plan only
  ProcessGroup group;                 ///< the processes sharing the points
  std::ostream* progress = nullptr;   ///< one line per point, or a redrawn one; nullptr: none
  bool progress_is_terminal = false;  ///< redraw one line
  std::ostream* notes = nullptr;      ///< what the policy changed (one thread); nullptr: none
};

struct SweepStudyOutcome {
  SweepPlan plan;
  std::string out_dir;
  bool ran = false;  ///< false for a dry run
  SweepRunOutcome run;
  /// On the first process when every point came in: the tracks, sweep.csv, sweep.json and
  /// the figures are written.
  std::optional<SweepTracks> tracks;
  int images = 0;  ///< sweep figures written
};

/// The sweep's thread policy: --jobs, else the cores divided among the processes; one thread
/// when the backend cannot solve in several at once (the reason then goes to `notes`). While
/// several points run at once, each solve gets one thread and the BLAS one thread
/// (sweep_runner.cpp), so that the workers do not fight over the cores.
int sweep_jobs(const BackendEntry& backend, std::optional<int> jobs, const ProcessGroup& group,
               std::ostream* notes);

/// Plans the sweep, refuses (InputError) a point whose model cannot fit in the memory or a
/// distributed backend under an MPI launch, runs the points and, on the first process, finishes
/// the sweep when every point came in (sweep.json marks it incomplete otherwise). Throws
/// std::runtime_error for an output directory that cannot be used.
SweepStudyOutcome run_sweep(Registry& registry, PluginLoader& plugins, const SweepRequest& request);

}  // namespace chladni
