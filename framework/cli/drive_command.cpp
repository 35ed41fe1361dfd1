#include "drive_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "chladni/drive_study.hpp"
#include "terminal_progress.hpp"

namespace chladni::cli {
namespace {

std::vector<double> numbers(const std::string& text, char sep, std::size_t count,
                            const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const auto end = text.find(sep, start);
    const std::string part = text.substr(start, end == std::string::npos ? end : end - start);
    try {
      std::size_t used = 0;
      out.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw InputError(kCommandLine, option, fmt::format("'{}' is not a number", part));
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (out.size() != count)
    throw InputError(
        kCommandLine, option,
        fmt::format("expected {} numbers separated by '{}', got '{}'", count, sep, text));
  return out;
}

// Fractions of a lattice (checked against [0, 1] where the lattice is found) or a mesh's x, y.
std::pair<double, double> fractions(const std::string& text, const std::string& option) {
  const auto v = numbers(text, ',', 2, option);
  return {v[0], v[1]};
}

// The command line's drive options, read and checked, as the study's overrides.
DriveOverrides overrides(const DriveArgs& a) {
  DriveOverrides o;
  if (a.at) o.at = fractions(*a.at, "--at");
  o.node = a.node;
  o.lattice = a.lattice;
  for (const auto& p : a.probes) o.probes.push_back(fractions(p, "--probe"));
  for (double f : a.frequency_hz)
    if (f <= 0)
      throw InputError(kCommandLine, "--frequency-hz", fmt::format("must be > 0 (got {})", f));
  o.frequencies_hz = a.frequency_hz;
  o.mode = a.mode;
  if (a.frequency_range) {
    const auto r = numbers(*a.frequency_range, ':', 3, "--frequency-range");
    if (r[0] < 0 || r[1] <= r[0] || r[2] < 2 || r[2] != std::floor(r[2]))
      throw InputError(kCommandLine, "--frequency-range",
                       "expected FMIN:FMAX:COUNT with 0 <= FMIN < FMAX, COUNT >= 2");
    if (r[2] > static_cast<double>(kMaxFrfFrequencies))
      throw InputError(kCommandLine, "--frequency-range",
                       fmt::format("{:.0f} frequencies are more than the limit of {} (the same "
                                   "as drive.frequency_range.count); use fewer, or several "
                                   "ranges one after another",
                                   r[2], kMaxFrfFrequencies));
    o.range = FrequencyRange{r[0], r[1], static_cast<int>(r[2])};
  }
  o.zeta = a.zeta;
  if (a.rayleigh) {
    const auto r = numbers(*a.rayleigh, ',', 2, "--rayleigh");
    o.rayleigh = std::pair{r[0], r[1]};
  }
  o.method = a.method;
  o.force = a.force;
  o.no_residual_correction = a.no_residual_correction;
  o.residual_terms = a.residual_terms;
  return o;
}

void print_outcome(const DriveOutcome& o, double force, const std::string& dir) {
  if (o.base)
    fmt::print("drive: {} (fields: total displacement; FRF: transmissibility |w|/U)\n",
               o.load.where);
  else
    fmt::print("drive: {:g} N at {}\n", force, o.load.where);
  fmt::print("method: {} ({})\n", o.method, o.method_reason);
  for (const auto& f : o.fields)
    fmt::print("  f = {:.8g} Hz: max |x| = {:.6g}, nearest mode {}\n", f.frequency_hz,
               f.x.cwiseAbs().maxCoeff(), f.nearest_mode);
  if (o.frf)
    for (const auto& p : o.frf->peaks)
      fmt::print("  peak at {:.6g} Hz, {} = {:.4g}, {}\n", p.frequency_hz, o.base ? "|w|/U" : "|x|",
                 p.amplitude,
                 p.modes.empty() ? std::string("no computed mode (above them: raise --modes)")
                                 : fmt::format("mode{} {}", p.modes.size() > 1 ? "s" : "",
                                               fmt::join(p.modes, "+")));
  for (const auto& n : o.notes) fmt::print(stderr, "note: {}\n", n);
  fmt::print("results: {}\n", dir);
}

}  // namespace

int drive_command(Registry& registry, PluginLoader& plugins, const DriveArgs& args) {
  return exit_code_of([&]() -> int {
    const Scenario scenario = read_scenario(registry, plugins, args);
    if (auto note = result_dir_note(args.out, scenario.name, "_drive"); note && !args.quiet)
      fmt::print(stderr, "note: {}\n", *note);
    const auto progress = make_progress(args.progress, args.quiet);
    const DriveRequest request{args.out, overrides(args), progress.get()};
    std::ostream silent(nullptr);
    const DriveStudyOutcome d =
        run_drive(scenario, registry, request, args.quiet ? silent : std::cout);
    if (!args.quiet) print_outcome(d.outcome, d.drive.force, d.out_dir);
    return d.status == SolveStatus::Converged ? kOk : kNotConverged;
  });
}

}  // namespace chladni::cli
