#pragma once
// The figures of a run: Chladni figures (seed gray and sand) for lattices, line plots for
// chains, ring views for rings, surfaces and animations with `figures: all`, and index.html.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "chladni/figures.hpp"
#include "chladni/run_data.hpp"

namespace chladni {

/// Modes to superpose in an extra animation (empty: none), e.g. {2, 3}.
struct FigureRequest {
  std::vector<int> animate;
  /// A link back from the gallery (text, relative URL): a sweep point's gallery to the sweep's.
  std::optional<std::pair<std::string, std::string>> back = std::nullopt;
};

/// Whether a group is drawn as a sheet (Chladni figures): a lattice, or a group with a Surface.
inline bool drawn_as_sheet(const NodeGroup& g) {
  return g.kind == GroupKind::Lattice || g.surface != nullptr;
}

/// A sheet's node values on a grid, for the figure library: a lattice's own grid, NaN at grid
/// points the lattice lacks (drawn as background); or a surface's linear field sampled from its
/// triangles on a square grid (NaN outside them), with its boundary as `outline`. `marked` nodes
/// (anchor springs) are flagged.
figures::LatticeField lattice_grid_field(const NodeModel& nodes, const NodeGroup& g,
                                         const std::vector<double>& field,
                                         const std::set<NodeId>& marked);

/// A FigureMaker for RunOptions::figures.
FigureMaker make_figure_maker(FigureRequest request = {});

}  // namespace chladni
