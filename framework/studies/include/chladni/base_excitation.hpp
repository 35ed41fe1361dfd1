#pragma once
// A base excitation (docs/driven-response.md, "Base excitation"): the fixed nodes c of a support
// move by U at phase 0, so the free unknowns w satisfy, exactly,
//   (a·K_ff + b·M_ff) w = −U (a·K_fc + b·M_fc) 1_c,
// with the damping factors a, b of harmonic_damping.hpp. The assembler drops the fixed rows and
// columns, so the coupling columns K_fc 1_c and M_fc 1_c are gathered here by running the
// components once more into a sink that keeps exactly those entries.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "chladni/drive_spec.hpp"
#include "chladni/generalized_problem.hpp"
#include "chladni/model.hpp"

namespace chladni {

struct BaseCoupling {
  double amplitude = 0;       ///< U [m]
  std::vector<NodeId> nodes;  ///< the fixed nodes that move
  Eigen::VectorXd stiffness;  ///< K_fc 1_c on the unknowns
  Eigen::VectorXd mass;       ///< M_fc 1_c on the unknowns
  Eigen::VectorXd node_mass;  ///< (M·1)_f: each unknown's row sum of the whole mass matrix
  /// ‖K·1‖ / ‖K‖ over the whole structure with every node moved by 1: 0 (to rounding) when a
  /// rigid translation carries no strain; larger when something holds the structure to a ground
  /// that does not move with the base (anchor springs, the string's walls) or when fixed nodes
  /// outside the base stay at rest.
  double rigid_defect = 0;
  std::string where;  ///< for the log and summary
};

/// The coupling of the base's nodes to the unknowns. Throws InputError when the structure has no
/// fixed node to move, or when `base.nodes` names a node that is not fixed.
BaseCoupling couple_base(const BaseExcitation& base, const Model& model,
                         const GeneralizedProblem& problem);

}  // namespace chladni
