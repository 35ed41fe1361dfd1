#pragma once
// The figures of a run: Chladni figures (seed gray and sand) for lattices, line plots for
// chains, ring views for rings, surfaces and animations with `figures: all`, and index.html.
#include <set>
#include <string>
#include <vector>

#include "chladni/figures.hpp"
#include "chladni/run_data.hpp"

namespace chladni {

/// Modes to superpose in an extra animation (empty: none), e.g. {2, 3}.
struct FigureRequest {
  std::vector<int> animate;
};

/// A lattice group's node values on its grid, for the figure library: NaN at grid points the
/// lattice lacks (drawn as background), `marked` nodes (anchor springs) flagged.
figures::LatticeField lattice_grid_field(const NodeModel& nodes, const NodeGroup& g,
                                         const std::vector<double>& field,
                                         const std::set<NodeId>& marked);

/// A FigureMaker for RunOptions::figures.
FigureMaker make_figure_maker(FigureRequest request = {});

}  // namespace chladni
