#include "chladni/sweep_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "chladni/expression.hpp"
#include "chladni/suggest.hpp"

namespace chladni {
namespace {

/// A range longer than this is a typo (a step of 1e-9), not a sweep.
constexpr long long kMaxRangeValues = 1000000;

double number(const std::string& text, const std::string& what) {
  try {
    return evaluate_expression(text, [](std::string_view) { return std::nullopt; });
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{} '{}' is not a number ({})", what, text, e.what()));
  }
}

long long count_of(const std::string& text) {
  const double v = number(text, "the count");
  if (v < 1 || std::floor(v) != v)
    throw std::invalid_argument(
        fmt::format("the count must be a whole number >= 1 (got {})", text));
  return static_cast<long long>(v);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= text.size(); ++k)
    if (k == text.size() || text[k] == separator) {
      parts.push_back(text.substr(start, k - start));
      start = k + 1;
    }
  return parts;
}

SweepAxis parse_values(SweepAxis axis, const std::string& values) {
  if (values.empty()) throw std::invalid_argument("no values after '='");
  const auto colon = split(values, ':');
  if (colon.size() == 4 && (colon[0] == "lin" || colon[0] == "log")) {
    const double from = number(colon[1], "FROM"), to = number(colon[2], "TO");
    const long long count = count_of(colon[3]);
    axis.log_spaced = colon[0] == "log";
    axis.values =
        axis.log_spaced ? log_range(from, to, count) : linear_range_by_count(from, to, count);
    return axis;
  }
  if (colon.size() == 3) {
    axis.values = linear_range_by_step(number(colon[0], "FROM"), number(colon[1], "TO"),
                                       number(colon[2], "STEP"));
    return axis;
  }
  if (colon.size() != 1)
    throw std::invalid_argument(fmt::format(
        "'{}' is neither a list (1,10,100) nor a range (FROM:TO:STEP, lin:FROM:TO:COUNT or "
        "log:FROM:TO:COUNT)",
        values));
  for (const auto& v : split(values, ',')) axis.values.push_back(number(v, "the value"));
  return axis;
}

}  // namespace

std::vector<double> linear_range_by_step(double from, double to, double step) {
  if (!(step != 0) || !std::isfinite(step))
    throw std::invalid_argument(fmt::format("the step must be a non-zero number (got {})", step));
  if ((to - from) * step < 0)
    throw std::invalid_argument(
        fmt::format("a step of {} never goes from {} to {}", step, from, to));
  // Rounding: 0:1:0.1 must end at 1, so allow TO to be missed by a millionth of a step.
  const double steps = std::floor((to - from) / step + 1e-6);
  if (steps + 1 > kMaxRangeValues)
    throw std::invalid_argument(
        fmt::format("the range has {:.0f} values, more than {}", steps + 1, kMaxRangeValues));
  std::vector<double> values;
  for (long long k = 0; k <= static_cast<long long>(steps); ++k) values.push_back(from + k * step);
  return values;
}

std::vector<double> linear_range_by_count(double from, double to, long long count) {
  if (count < 1 || count > kMaxRangeValues)
    throw std::invalid_argument(
        fmt::format("the count must lie in [1, {}] (got {})", kMaxRangeValues, count));
  if (count == 1) return {from};
  std::vector<double> values;
  for (long long k = 0; k < count; ++k)
    values.push_back(k + 1 == count ? to : from + (to - from) * k / double(count - 1));
  return values;
}

std::vector<double> log_range(double from, double to, long long count) {
  if (!(from > 0) || !(to > 0))
    throw std::invalid_argument(
        fmt::format("a log range needs FROM and TO > 0 (got {} and {})", from, to));
  std::vector<double> values;
  for (double e : linear_range_by_count(std::log10(from), std::log10(to), count))
    values.push_back(std::pow(10.0, e));
  values.front() = from;  // exact ends: 10^log10(x) need not give x back
  values.back() = to;
  return values;
}

SweepAxis parse_over_option(const std::string& text) {
  const auto eq = text.find('=');
  const std::string name = eq == std::string::npos ? text : text.substr(0, eq);
  SweepAxis axis{name, {}, false, kCommandLine, "--over " + name};
  try {
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument(fmt::format("expected NAME=VALUES, got '{}'", text));
    return parse_values(axis, text.substr(eq + 1));
  } catch (const std::invalid_argument& e) {
    throw InputError(kCommandLine, axis.key_path, e.what());
  }
}

long long sweep_point_count(const SweepSpec& spec) {
  if (spec.axes.empty()) return 0;
  if (spec.combine == SweepCombine::Zip) return static_cast<long long>(spec.axes[0].values.size());
  long long n = 1;
  for (const auto& a : spec.axes) {
    const auto size = static_cast<long long>(a.values.size());
    n = size != 0 && n > (1LL << 40) / size ? (1LL << 40) : n * size;
  }
  return n;
}

void validate_sweep(const SweepSpec& spec, long long max_points, DiagnosticList& diagnostics) {
  if (spec.axes.empty()) {
    diagnostics.error(spec.mark, "sweep.over",
                      "nothing to sweep: name at least one parameter (sweep.over or --over)");
    return;
  }
  // sweep.csv has a column per swept parameter beside these.
  static const std::set<std::string> reserved = {
      "point", "mode", "eigenvalue", "frequency_hz", "cluster",    "multiplicity",
      "track", "mac",  "match",      "parent_point", "parent_mode"};
  std::set<std::string> names;
  for (const auto& a : spec.axes) {
    if (reserved.count(a.name))
      diagnostics.error(
          a.mark, a.key_path,
          fmt::format("'{}' names a column of sweep.csv; rename the parameter", a.name));
    if (!names.insert(a.name).second)
      diagnostics.error(a.mark, a.key_path, fmt::format("'{}' is swept twice", a.name));
    if (a.values.empty()) diagnostics.error(a.mark, a.key_path, "the list of values is empty");
    for (double v : a.values)
      if (!std::isfinite(v))
        diagnostics.error(a.mark, a.key_path, fmt::format("the value {} is not finite", v));
    if (spec.combine == SweepCombine::Zip && a.values.size() != spec.axes[0].values.size())
      diagnostics.error(
          a.mark, a.key_path,
          fmt::format("a zipped sweep needs axes of one length: '{}' has {} values, "
                      "'{}' has {}",
                      a.name, a.values.size(), spec.axes[0].name, spec.axes[0].values.size()));
  }
  const long long n = sweep_point_count(spec);
  if (n > max_points)
    diagnostics.error(
        spec.mark, "sweep",
        fmt::format("the sweep has {} points, more than the limit of {}", n, max_points));
}

void check_sweep_parameters(const SweepSpec& spec, const std::vector<std::string>& declared,
                            DiagnosticList& diagnostics) {
  for (const auto& a : spec.axes)
    if (std::find(declared.begin(), declared.end(), a.name) == declared.end())
      diagnostics.error(a.mark, a.key_path,
                        unknown_name_message("parameter", a.name, declared) +
                            "; a swept parameter must be declared under 'parameters:'");
}

std::vector<SweepPoint> expand_sweep(const SweepSpec& spec) {
  std::vector<SweepPoint> points;
  const long long count = sweep_point_count(spec);
  const std::size_t axes = spec.axes.size();
  for (long long p = 0; p < count; ++p) {
    SweepPoint point{static_cast<int>(p), {}, p == 0 ? -1 : static_cast<int>(p - 1), -1};
    if (spec.combine == SweepCombine::Zip) {
      for (const auto& a : spec.axes) point.values.push_back(a.values[p]);
      points.push_back(point);
      continue;
    }
    // Mixed-radix digits, the last axis fastest; the parent steps back the last non-zero digit.
    std::vector<long long> digit(axes);
    long long rest = p, stride = 1;
    for (std::size_t a = axes; a-- > 0;) {
      const auto size = static_cast<long long>(spec.axes[a].values.size());
      digit[a] = rest % size;
      rest /= size;
    }
    for (std::size_t a = 0; a < axes; ++a) point.values.push_back(spec.axes[a].values[digit[a]]);
    for (std::size_t a = axes; a-- > 0;) {
      if (digit[a] != 0) {
        point.parent = static_cast<int>(p - stride);
        point.changed_axis = static_cast<int>(a);
        break;
      }
      stride *= static_cast<long long>(spec.axes[a].values.size());
    }
    points.push_back(point);
  }
  return points;
}

}  // namespace chladni
