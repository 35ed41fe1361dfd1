#pragma once
// The figures of a run: Chladni figures (seed gray and sand) for lattices, line plots for
// chains, ring views for rings, surfaces and animations with `figures: all`, and index.html.
#include <string>
#include <vector>

#include "chladni/run_data.hpp"

namespace chladni {

/// Modes to superpose in an extra animation (empty: none), e.g. {2, 3}.
struct FigureRequest {
  std::vector<int> animate;
};

/// A FigureMaker for RunOptions::figures.
FigureMaker make_figure_maker(FigureRequest request = {});

}  // namespace chladni
