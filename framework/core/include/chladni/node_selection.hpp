#pragma once
// A node selection as written in a scenario, before it is resolved against the node model.
#include <string>
#include <vector>

#include "chladni/diagnostics.hpp"

namespace chladni {

/// One term of a selection. Terms of a selection are concatenated in order; a node chosen twice
/// is kept once, at its first position.
struct NodeSelectionTerm {
  enum class Kind {
    Set,      ///< a whole named set: "sheet.corners", or a group name for all its nodes
    Indices,  ///< 1-based positions within a named set: {set: ring, indices: [1, 21, 41, 61]}
    PerEdge   ///< v nodes on each lattice edge: {set: sheet, per_edge: 3, placement: seed}
  };
  Kind kind = Kind::Set;
  std::string set = {};
  std::vector<long long> indices = {};
  long long per_edge = 0;
  std::string placement = "seed";  ///< "seed" or "symmetric"
  SourceMark mark = {};
  std::string key_path = {};
};

/// A node selection: what a component parameter or the `fixed:` list names.
struct NodeSelection {
  std::vector<NodeSelectionTerm> terms = {};
  SourceMark mark = {};
  std::string key_path = {};
};

}  // namespace chladni
