#pragma once
// Candidate mirror symmetries of a model's lattices: x → nx+1−i, y → ny+1−j and, for square
// lattices, the diagonal (i, j) → (j, i). Nodes outside lattices map to themselves.
#include <string>
#include <vector>

#include "chladni/generalized_problem.hpp"
#include "chladni/node_model.hpp"

namespace chladni {

/// A mirror of the node geometry expressed on the unknowns: unknown d maps to image[d]. It is a
/// candidate only; it is a symmetry of the pencil when PᵀKP = K and PᵀMP = M (see
/// canonical_basis.hpp), which the framework checks before using it.
struct DofMirror {
  std::string name;  ///< "x", "y" or "diagonal"
  std::vector<Eigen::Index> image;
};

/// The mirrors under which every free node maps to a free node, as permutations of the unknowns.
/// Whether K and M are invariant is checked later (is_pencil_symmetry), on the assembled values.
std::vector<DofMirror> lattice_mirrors(const NodeModel& nodes, const GeneralizedProblem& problem);

/// True when PᵀKP = K and PᵀMP = M entry by entry, to a relative 1e-13 of the largest entry
/// (uniform components assemble equal values; the slack only absorbs summation order).
bool is_pencil_symmetry(const GeneralizedProblem& problem, const DofMirror& mirror);

}  // namespace chladni
