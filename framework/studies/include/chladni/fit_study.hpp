#pragma once
// `chladni fit` (docs/fit.md): estimates named model constants from measured natural frequencies
// by Gauss–Newton least squares on the eigenvalue sensitivities, in log-parameters, pairing the
// measured frequencies with the model's modes by number or order and then by MAC.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario_request.hpp"

namespace chladni {

/// One measured frequency, as read from the CSV.
struct MeasuredFrequency {
  double frequency_hz = 0;
  std::optional<int> mode;  ///< the model's mode number (1-based, as `chladni run` numbers them)
  int line = 0;             ///< of the CSV, for messages
};

/// Reads `frequency_hz` and the optional `mode` column; throws InputError naming file:line.
std::vector<MeasuredFrequency> read_measured_csv(const std::string& path);

struct FitRequest : ScenarioRequest {
  std::string measured;            ///< the CSV of measured frequencies
  std::vector<std::string> names;  ///< what to fit (docs/fit.md, "Names")
  std::string out_dir;             ///< empty: out/<scenario name>_fit
  int max_iterations = 30;
  /// Converged when no log-parameter changes by more than this in a step (a relative change).
  double step_tolerance = 1e-10;
  /// Below this MAC between a paired mode and its best match at the next step, the pairing is lost.
  double min_mac = 0.8;
};

/// A fitted name: where it acts and its value.
struct FittedValue {
  std::string name;
  std::vector<std::string> targets;  ///< "parameters.T" or "membrane 'drum' T", for the report
  double initial = 0, value = 0;
  std::optional<double> uncertainty;  ///< one standard deviation; none when m = n
};

struct FitPair {
  int mode = 0;  ///< 1-based model mode
  double measured_hz = 0, model_hz = 0;
  double mac = 1;  ///< with the mode paired at the previous step (1 at the first)
};

struct FitIteration {
  int iteration = 0;
  double rms = 0;  ///< root mean square of ln(f_model / f_measured)
  std::vector<double> values;
  double step = 0;  ///< largest |Δ ln p| taken
};

struct FitOutcome {
  std::string scenario_name;
  std::vector<FittedValue> fitted;
  std::vector<FitPair> pairs;
  std::vector<double> initial_model_hz;  ///< per pair, before the fit
  std::vector<FitIteration> history;
  bool converged = false;
  std::string stop_reason;
  double rms = 0;              ///< of ln(f_model / f_measured) at the end
  int degrees_of_freedom = 0;  ///< frequencies − unknowns
  std::string uncertainty_note;
  std::vector<std::string> notes;
  std::string out_dir;
};

/// Reads the scenario (with its plugins and backend module), the CSV, fits and writes
/// DIR/fit.json, DIR/summary.json and DIR/fit.png (staged: the directory appears only when
/// complete). Throws InputError for bad input or a fit that cannot be made (unknown or ambiguous
/// names, fewer frequencies than unknowns, modes that cannot be paired, constants the
/// frequencies cannot tell apart); a fit that does not converge is returned with converged false
/// (and written); when an eigensolve fails, it is returned with converged false, the reason in
/// stop_reason and an empty out_dir (nothing written). A frequency band (--max-frequency-hz) is
/// refused: the fit computes the lowest modes it needs.
FitOutcome run_fit(Registry& registry, PluginLoader& plugins, const FitRequest& request,
                   std::ostream& log);

}  // namespace chladni
