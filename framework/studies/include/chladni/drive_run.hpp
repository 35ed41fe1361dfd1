#pragma once
// `chladni drive`: the steady-state response to a harmonic force, (a·K + b·M) x = f, at
// chosen frequencies (response fields and figures) or over a range (frequency response, FRF).
#include <Eigen/Dense>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "chladni/base_excitation.hpp"
#include "chladni/drive_load.hpp"
#include "chladni/drive_spec.hpp"
#include "chladni/modal_analysis.hpp"
#include "chladni/progress.hpp"

namespace chladni {

/// The response at one frequency asked for.
struct DriveField {
  double frequency_hz = 0;
  Eigen::VectorXcd x;           ///< on the unknowns
  int nearest_mode = 0;         ///< 1-based mode whose frequency is nearest
  double truncation_bound = 0;  ///< modal method: bound on ‖x_exact − x‖_M (else 0)
};

/// A resonance peak of the drive point's amplitude.
struct FrfPeak {
  double frequency_hz = 0;
  double amplitude = 0;
  std::vector<int> modes;  ///< the computed modes (a cluster) nearest to the peak
};

/// Response at the drive point and probes over a frequency range.
struct FrfTable {
  std::vector<double> frequencies_hz;
  std::vector<std::string> points;  ///< "drive", "probe1", …
  std::vector<std::string> where;   ///< each point's node, described
  Eigen::MatrixXcd values;          ///< frequencies × points
  /// Per frequency: the modal method's bound on ‖x_exact − x‖_M (0 for the direct method).
  std::vector<double> truncation_bounds;
  std::vector<double> relative_bounds;  ///< truncation_bounds over ‖x‖_M
  std::vector<FrfPeak> peaks;
};

struct DriveOutcome {
  std::string method;  ///< "modal" or "direct", as used
  std::string method_reason;
  DriveLoad load;
  std::vector<DriveField> fields;
  std::optional<FrfTable> frf;
  std::vector<std::string> notes;  ///< e.g. a range above the computed modes
  /// A base excitation: the supports that moved and by how much. Then each field's x is the free
  /// nodes' total displacement (the base's nodes move by U), and the FRF is the transmissibility.
  std::optional<BaseCoupling> base;
};

/// Computes the drive on an assembled, solved system; throws InputError for a drive that cannot
/// be placed or has no frequency. A base excitation (`drive.base`) needs `base`, its coupling
/// (couple_base). `progress`, when given, sees the frequencies done of a frequency response.
DriveOutcome compute_drive(const DriveSpec& drive, const NodeModel& nodes,
                           const GeneralizedProblem& problem, const ModalResult& modal,
                           const BaseCoupling* base = nullptr,
                           ProgressReporter* progress = nullptr);

/// The method `auto` picks: direct (exact, one sparse LU per frequency) for up to
/// kDirectAutoLimit frequencies, modal (one solve in all) above.
constexpr int kDirectAutoLimit = 10;

}  // namespace chladni
