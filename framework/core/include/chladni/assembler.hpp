#pragma once
// Global assembly: components emit entries through a sink; the assembler eliminates fixed
// nodes, builds sparse K and M, and checks that the result is a valid symmetric pencil.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "chladni/generalized_problem.hpp"
#include "chladni/model.hpp"
#include "chladni/progress.hpp"

namespace chladni {

struct AssembledSystem {
  GeneralizedProblem problem;
  std::map<std::string, std::vector<NodeId>> marks;  ///< tag -> nodes (e.g. "spring")
  double asymmetry = 0;                              ///< max |K - Kᵀ| / max |K|
  long long entries = 0;                             ///< entries emitted by components
  long long fixed_nodes = 0;
  /// Rows [first, last) that were assembled when assembly was restricted to some rows; the other
  /// rows of K and M are empty. nullopt: the whole pencil.
  std::optional<std::pair<long long, long long>> owned_rows;
};

/// Asked once the unknowns are numbered: the rows this process assembles, or nullopt for all.
using RowOwnership = std::function<std::optional<std::pair<long long, long long>>(long long)>;

/// Throws InputError when the pencil is not valid (a free node without mass, no unknowns left,
/// a non-symmetric K, a non-finite entry). With `owned_rows`, only entries whose row is owned
/// are kept (a distributed solve), and the checks cover the owned rows.
/// `progress` (optional) sees the phase "assembly" and how many entries are placed.
AssembledSystem assemble(const Model& model, const RowOwnership& owned_rows = {},
                         ProgressReporter* progress = nullptr);

/// assemble(), with the scenario's file (ModelSpec::file) named in input errors found on the way
/// (they come from the assembled matrices, not from one place in the file).
AssembledSystem assemble_scenario(const ModelSpec& scenario, const Model& model,
                                  const RowOwnership& owned_rows = {},
                                  ProgressReporter* progress = nullptr);

}  // namespace chladni
