#pragma once
// A harmonic drive: where a sinusoidal force acts, at which frequencies, with which damping and
// solution method. From a scenario's `drive:` section and/or `chladni drive` options.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "chladni/diagnostics.hpp"
#include "chladni/node_selection.hpp"

namespace chladni {

struct FrequencyRange {
  double min_hz = 0, max_hz = 0;
  int count = 0;  ///< frequencies from min to max inclusive, equally spaced
};

/// Most frequencies of a frequency response (drive.frequency_range.count, --frequency-range),
/// as kMaxSweepPoints bounds a sweep: frf.csv then stays below some 100 MB.
constexpr long long kMaxFrfFrequencies = 1000000;

/// Structural damping with loss factor 2ζ, K(1 + 2iζ) (mode k then has the damping ratio ζ at its
/// resonance), or Rayleigh damping C = αM + βK when given.
struct DampingSpec {
  double zeta = 0.01;
  std::optional<std::pair<double, double>> rayleigh;  ///< (α, β)
};

/// A base excitation: the supports move, the structure responds (a Chladni plate on a centre post
/// moved by a wave driver). The fixed nodes of `nodes` (all fixed nodes when not given) move by
/// `amplitude` [m] at phase 0; every other fixed node, and every ground spring, stays at rest.
struct BaseExcitation {
  double amplitude = 0;
  std::optional<NodeSelection> nodes;
};

/// Default number of terms of the modal method's residual series (docs/driven-response.md).
constexpr int kResidualTerms = 10;

struct DriveSpec {
  // Where: exactly one of `at`, `node`, `over`.
  std::optional<std::pair<double, double>> at;    ///< fractions of the lattice's width and height
  std::string lattice;                            ///< lattice of `at` and probes; "" = the first
  std::string node;                               ///< "17" (global, 1-based) or "sheet(3,5)"
  std::optional<NodeSelection> over;              ///< the force spread evenly over these nodes
  std::optional<BaseExcitation> base;             ///< instead of a force: the supports move
  std::vector<std::pair<double, double>> probes;  ///< extra FRF points, fractions like `at`
  // When: at most one of these.
  std::vector<double> frequencies_hz;
  std::optional<int> mode;  ///< at the mode-th eigenfrequency (1-based)
  std::optional<FrequencyRange> range;
  DampingSpec damping;
  std::string method = "auto";  ///< modal | direct | auto
  double force = 1.0;           ///< total force amplitude [N]
  /// Modal method: add the response of the modes left out (residual flexibility), with
  /// `residual_terms` terms of its series in ω² (1: the classical static correction).
  bool residual_correction = true;
  int residual_terms = kResidualTerms;
  SourceMark mark;
};

}  // namespace chladni
