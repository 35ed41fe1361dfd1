#pragma once
// A parameter sweep: which named scenario parameters vary, over which values, and how the axes
// combine into points. From a scenario's `sweep:` section or `chladni sweep --over`.
#include <string>
#include <vector>

#include "chladni/diagnostics.hpp"

namespace chladni {

/// One swept parameter and its values, in the order they are run.
struct SweepAxis {
  std::string name;  ///< a parameter declared under `parameters:`
  std::vector<double> values;
  bool log_spaced = false;  ///< written as a log range: plotted on a log axis
  SourceMark mark;          ///< where it was written, for errors
  std::string key_path;     ///< "sweep.over.Fs" or "--over Fs"
};

enum class SweepCombine { Grid, Zip };

struct SweepSpec {
  std::vector<SweepAxis> axes;
  /// Grid: every combination, the last axis varying fastest. Zip: the k-th value of every axis
  /// together (all axes the same length).
  SweepCombine combine = SweepCombine::Grid;
  /// A tracked match with a MAC below this is flagged as low confidence in sweep.csv.
  double low_mac = 0.8;
  SourceMark mark;
};

/// One point of a sweep.
struct SweepPoint {
  int index = 0;               ///< 0-based, in run order
  std::vector<double> values;  ///< one per axis
  /// The neighbouring point its modes are tracked from (-1 for the first): in a grid, the point
  /// one step back along the last axis whose index is not zero, so every tracking step changes
  /// one parameter by one step; in a zip, the previous point.
  int parent = -1;
  int changed_axis = -1;  ///< the axis that differs from the parent (-1: all, in a zip)
};

/// Expands the axes into points; the spec must be valid (see validate_sweep).
std::vector<SweepPoint> expand_sweep(const SweepSpec& spec);

/// Checks what can be checked without the scenario: non-empty axes, distinct names, equal
/// lengths in a zip, finite values, and at most `max_points` points. Adds to `diagnostics`.
void validate_sweep(const SweepSpec& spec, long long max_points, DiagnosticList& diagnostics);

/// Reports every axis that names no declared parameter, with a did-you-mean.
void check_sweep_parameters(const SweepSpec& spec, const std::vector<std::string>& declared,
                            DiagnosticList& diagnostics);

/// Parses one `--over NAME=VALUES`: "1,10,100" (a list), "0:75:5" (FROM:TO:STEP, TO included
/// when a step lands on it), "lin:0:1:5" (5 values from 0 to 1) or "log:1:1e4:5" (5 values
/// spaced evenly in log from 1 to 1e4). Throws InputError naming the option.
SweepAxis parse_over_option(const std::string& text);

/// Values of a linear range by step (TO included when reached, within rounding) or by count.
std::vector<double> linear_range_by_step(double from, double to, double step);
std::vector<double> linear_range_by_count(double from, double to, long long count);
/// Values spaced evenly in log from `from` to `to` (both > 0).
std::vector<double> log_range(double from, double to, long long count);

/// The number of points the spec expands to (saturates instead of overflowing).
long long sweep_point_count(const SweepSpec& spec);

}  // namespace chladni
