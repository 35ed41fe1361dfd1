#pragma once
// The flow of `chladni drive` (docs/driven-response.md): the scenario's `drive:` section with the
// command line's changes, the model prepared as for a run (both memory guards), the modes, the
// response and its result directory.
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "chladni/drive_run.hpp"
#include "chladni/drive_spec.hpp"
#include "chladni/progress.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

/// What the command line replaces in the `drive:` section, already read and checked: each that
/// is set replaces the matching part (where, when, damping, method, force, residual series).
struct DriveOverrides {
  std::optional<std::pair<double, double>> at;
  std::optional<std::string> node, lattice;
  std::vector<std::pair<double, double>> probes;
  std::vector<double> frequencies_hz;
  std::optional<int> mode;
  std::optional<FrequencyRange> range;
  std::optional<double> zeta;
  std::optional<std::pair<double, double>> rayleigh;
  std::optional<std::string> method;
  std::optional<double> force;
  bool no_residual_correction = false;
  std::optional<int> residual_terms;
};

struct DriveRequest {
  std::string out_dir;  ///< empty: out/<scenario name>_drive
  DriveOverrides overrides;
  ProgressReporter* progress = nullptr;  ///< sees assembly and the solve; nullptr: nobody
};

struct DriveStudyOutcome {
  DriveSpec drive;  ///< as it was computed: the section with the overrides
  DriveOutcome outcome;
  SolveStatus status = SolveStatus::Converged;  ///< of the modal solve
  std::string out_dir;                          ///< the result directory written
};

/// The scenario's `drive:` section (or an empty one) with `overrides` applied.
DriveSpec merge_drive(const Scenario& scenario, const DriveOverrides& overrides);

/// Prepares, solves and drives the scenario and writes the result directory. `log` gets what a
/// frequency band resolves to. Throws InputError for input problems (a model too large for the
/// memory included) and std::runtime_error for an output that cannot be written.
DriveStudyOutcome run_drive(Scenario scenario, const Registry& registry,
                            const DriveRequest& request, std::ostream& log);

}  // namespace chladni
