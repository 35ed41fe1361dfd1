#pragma once
// Running a sweep's points: in parallel threads (and over MPI ranks), each point into its own
// atomically committed result directory, skipping points already there from an interrupted run,
// with each worker's backend and last modes reused as the next point's start.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "chladni/registry.hpp"
#include "chladni/run_pipeline.hpp"
#include "chladni/sweep_plan.hpp"

namespace chladni {

/// The processes of an MPI launch sharing the points; the default is this process alone.
struct ProcessGroup {
  int rank = 0, size = 1;
  /// Waits for every process; returns the sum of `value` over them (a count of failures).
  std::function<long long(long long value)> sum_all = [](long long v) { return v; };
};

struct SweepRunOptions {
  std::string out_dir;
  FigureMaker figures;
  int jobs = 1;       ///< threads on this process
  bool reuse = true;  ///< keep each worker's backend and start from its last modes
  ProcessGroup group;
  std::ostream* progress = nullptr;   ///< where progress goes; nullptr: nowhere
  bool progress_is_terminal = false;  ///< redraw one line instead of printing one per point
};

struct PointRun {
  bool resumed = false;   ///< found complete from an earlier run
  bool computed = false;  ///< computed now
  bool converged = true;
  std::string error;  ///< why it failed, empty if it did not
  double seconds = 0;
  std::string reused;  ///< what the backend reused
  int iterations = 0;
};

struct SweepRunOutcome {
  std::vector<PointRun> points;  ///< by point index; on this process, its own points only
  int computed = 0, resumed = 0, failed = 0, not_converged = 0;  ///< summed over processes
  double seconds = 0;
};

/// Whether a point directory holds a complete result for this key.
bool point_is_complete(const std::string& dir, const std::string& key);

/// Throws std::runtime_error when the output directory cannot be used (a user's own folder).
SweepRunOutcome run_sweep_points(const SweepPlan& plan, const Registry& registry,
                                 const SweepRunOptions& options);

/// The files a point directory holds for tracking, beside the usual results.
inline constexpr const char* kPointModesFile = "modes.npy";
inline constexpr const char* kPointMassModesFile = "mass_modes.npy";
inline constexpr const char* kPointKeyFile = "sweep_point.json";

}  // namespace chladni
