#pragma once
// Global assembly: components emit entries through a sink; the assembler eliminates fixed
// nodes, builds sparse K and M, and checks that the result is a valid symmetric pencil.
#include <map>
#include <string>
#include <vector>

#include "chladni/generalized_problem.hpp"
#include "chladni/model.hpp"

namespace chladni {

struct AssembledSystem {
  GeneralizedProblem problem;
  std::map<std::string, std::vector<NodeId>> marks;  ///< tag -> nodes (e.g. "spring")
  double asymmetry = 0;           ///< max |K - Kᵀ| / max |K|
  long long entries = 0;          ///< entries emitted by components
  long long fixed_nodes = 0;
};

/// Throws InputError when the pencil is not valid (a free node without mass, no unknowns left,
/// a non-symmetric K, a non-finite entry).
AssembledSystem assemble(const Model& model);

}  // namespace chladni
