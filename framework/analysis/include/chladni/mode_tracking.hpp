#pragma once
// Matching the modes of one sweep point to those of a neighbouring point, so that a mode keeps
// its track id through eigenvalue crossings and veering: the mass-weighted modal assurance
// criterion (MAC), a subspace MAC inside clusters of repeated eigenvalues, and an optimal
// one-to-one assignment (Hungarian method).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace chladni {

/// What tracking needs of one point's modes.
struct TrackedModes {
  Eigen::MatrixXd X;         ///< unknowns × modes
  Eigen::MatrixXd MX;        ///< M X, with this point's mass matrix
  std::vector<int> cluster;  ///< cluster id of each mode (equal ids: one repeated eigenvalue)
};

/// MAC between the modes of `a` (rows) and `b` (columns), in [0, 1]. With one mass matrix M,
/// MAC(i, j) = (xᵢᵀ M yⱼ)² / ((xᵢᵀ M xᵢ)(yⱼᵀ M yⱼ)); when the masses of the two points differ the
/// cross product is the mean of xᵢᵀ M_b yⱼ and yⱼᵀ M_a xᵢ. Inside a block of clusters (A, B) with
/// more than one mode on either side, the basis within a cluster is arbitrary, so every entry of
/// the block holds the subspace MAC ‖Ĉ_AB‖²_F / min(|A|, |B|): the mean squared cosine of the
/// principal angles, which does not depend on that basis.
Eigen::MatrixXd mac_matrix(const TrackedModes& a, const TrackedModes& b);

/// The same as mac_matrix but without the subspace step: one entry per pair of vectors.
Eigen::MatrixXd vector_mac_matrix(const TrackedModes& a, const TrackedModes& b);

/// A one-to-one assignment of columns to rows maximising the total score (rows and columns may
/// differ in number; unmatched columns get -1). O(n³).
std::vector<int> best_assignment(const Eigen::MatrixXd& score);

/// How a mode's track was decided.
enum class MatchKind { First, Matched, Low, New, ByOrder };
std::string match_name(MatchKind kind);

struct ModeMatch {
  int parent_mode = -1;  ///< 0-based mode of the parent point, -1 when none
  double mac = 0;        ///< MAC of the match (NaN when none could be computed)
  MatchKind kind = MatchKind::First;
};

/// Matches each mode of `child` to a mode of `parent`. A match with MAC >= low_mac is
/// confident; below it is flagged Low; below new_track_mac the mode is taken to be a new one
/// (it entered the computed window) and starts a new track. Points with different numbers of
/// unknowns cannot be compared: their modes are matched by order.
/// Below this MAC a mode is taken to have entered the computed window: it starts a new track.
inline constexpr double kNewTrackMac = 0.3;

/// `mac`, when given, receives mac_matrix(parent, child) (empty when they cannot be compared).
std::vector<ModeMatch> match_modes(const TrackedModes& parent, const TrackedModes& child,
                                   double low_mac, double new_track_mac = kNewTrackMac,
                                   Eigen::MatrixXd* mac = nullptr);

}  // namespace chladni
