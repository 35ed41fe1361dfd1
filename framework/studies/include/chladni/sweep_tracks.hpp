#pragma once
// Mode tracking over a finished sweep: each point's modes are matched to those of its parent
// point (SweepPoint::parent) by MAC (mode_tracking.hpp), and track ids are handed down the tree,
// so a mode keeps its id through crossings and veering.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "chladni/mode_tracking.hpp"
#include "chladni/sweep_plan.hpp"

namespace chladni {

/// One row of sweep.csv: one mode of one point.
struct SweepModeRow {
  int point = 0;  ///< 1-based
  int mode = 0;   ///< 1-based
  double eigenvalue = 0, frequency_hz = 0;
  int cluster = 0, multiplicity = 1;
  int track = 0;    ///< 1-based track id
  ModeMatch match;  ///< parent_mode 0-based, -1 when none
};

struct SweepTracks {
  std::vector<SweepModeRow> rows;  ///< in point order
  /// rows[first_row[k], first_row[k + 1]) are point k's (by index); one entry more than points.
  std::vector<std::size_t> first_row;
  /// Per point (by index): the MAC matrix against its parent (rows: parent's modes), empty for
  /// the first point.
  std::vector<Eigen::MatrixXd> mac;
  int tracks = 0;       ///< how many track ids were handed out
  int low_matches = 0;  ///< matches flagged low
  int new_tracks = 0;   ///< modes that started a track after the first point
};

/// Reads every point's results from `out_dir` (they must be complete) and tracks the modes.
/// Throws std::runtime_error naming a file that cannot be read.
SweepTracks track_sweep(const SweepPlan& plan, const std::string& out_dir);

}  // namespace chladni
