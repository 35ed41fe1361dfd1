#pragma once
// explore.html: the virtual Chladni experiment of a lattice-based result (docs/explore.md). The
// page superposes the computed modes of the first lattice in the browser, with the structural
// damping of `chladni drive` (loss factor 2ζ), so a click sets the drive point and a slider the
// frequency. Its data, explore-data.js, is loaded by a <script> tag (a file:// page may not
// fetch()): a JSON header and the float32 sidecar, base64-encoded.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "chladni/run_data.hpp"

namespace chladni {

/// What the page starts with; a drive result passes its own drive.
struct ExploreStart {
  std::string kind = "run";  ///< "run" or "drive": shown on the page
  /// Structural damping ratio ζ. A run's page starts at 0.001: at ζ = 0.01 a point force's local
  /// field and the neighbouring modes blur the sand's lines (the drum at its 7+8 pair shows
  /// fragments and a central blob), at 0.001 the resonant mode dominates and the lines are clean.
  double zeta = 0.001;
  double force = 1.0;                             ///< force amplitude [N]
  std::optional<std::pair<double, double>> at;    ///< drive point, fractions of width, height
  std::vector<std::pair<double, double>> probes;  ///< probe points, fractions
  std::optional<double> frequency_hz;             ///< initial frequency
  std::string lattice;                            ///< "" = the first lattice
  std::string note;                               ///< e.g. the drive used Rayleigh damping
};

/// Largest number of samples per side of the page's grid: a larger lattice is decimated to every
/// s-th node (s = ceil((n-1)/(kExploreSamples-1))), so each sample is a node's exact value.
constexpr long long kExploreSamples = 200;

/// Writes explore.html and explore-data.js into `dir`; returns false (writing nothing) when the
/// scenario has no such lattice or no mode. Throws std::runtime_error naming a file it cannot
/// write.
bool write_explore_page(const RunData& run, const ExploreStart& start, const std::string& dir);

/// The script of the sweep index's point slider (render/assets/sweep_slider.js).
const std::string& sweep_slider_script();

}  // namespace chladni
