#include "drive_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "chladni/assembler.hpp"
#include "chladni/drive_outputs.hpp"
#include "chladni/drive_run.hpp"
#include "chladni/frequency_band.hpp"
#include "chladni/model.hpp"
#include "chladni/run_pipeline.hpp"
#include "chladni/scenario_loader.hpp"
#include "chladni/study_sections.hpp"
#include "terminal_progress.hpp"

namespace chladni::cli {
namespace {

const SourceMark kCommandLine{"<command line>", 0, 0};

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

// Command-line choices replace the matching part of the scenario's `drive:` section.
DriveSpec merged(const Scenario& sc, const DriveArgs& a) {
  const DriveSpec* written = drive_section(sc);
  DriveSpec d = written ? *written : DriveSpec{};
  if (a.at || a.node) d.at.reset(), d.node.clear(), d.over.reset();
  if (a.at) d.at = fractions(*a.at, "--at");
  if (a.node) d.node = *a.node;
  if (a.lattice) d.lattice = *a.lattice;
  if (!a.probes.empty()) d.probes.clear();
  for (const auto& p : a.probes) d.probes.push_back(fractions(p, "--probe"));
  if (!a.frequency_hz.empty() || a.mode || a.frequency_range)
    d.frequencies_hz.clear(), d.mode.reset(), d.range.reset();
  for (double f : a.frequency_hz)
    if (f <= 0)
      throw InputError(kCommandLine, "--frequency-hz", fmt::format("must be > 0 (got {})", f));
  d.frequencies_hz = a.frequency_hz.empty() ? d.frequencies_hz : a.frequency_hz;
  if (a.mode) d.mode = *a.mode;
  if (a.frequency_range) {
    const auto r = numbers(*a.frequency_range, ':', 3, "--frequency-range");
    if (r[0] < 0 || r[1] <= r[0] || r[2] < 2 || r[2] != std::floor(r[2]))
      throw InputError(kCommandLine, "--frequency-range",
                       "expected FMIN:FMAX:COUNT with 0 <= FMIN < FMAX, COUNT >= 2");
    d.range = FrequencyRange{r[0], r[1], static_cast<int>(r[2])};
  }
  if (a.zeta) d.damping = {*a.zeta, std::nullopt};
  if (a.rayleigh) {
    const auto r = numbers(*a.rayleigh, ',', 2, "--rayleigh");
    d.damping.rayleigh = std::pair{r[0], r[1]};
  }
  if (a.method) d.method = *a.method;
  if (a.force) d.force = *a.force;
  if (a.no_residual_correction) d.residual_correction = false;
  if (a.residual_terms) d.residual_terms = *a.residual_terms;
  return d;
}

void print_outcome(const DriveOutcome& o, double force, const std::string& dir) {
  fmt::print("drive: {:g} N at {}\nmethod: {} ({})\n", force, o.load.where, o.method,
             o.method_reason);
  for (const auto& f : o.fields)
    fmt::print("  f = {:.8g} Hz: max |x| = {:.6g}, nearest mode {}\n", f.frequency_hz,
               f.x.cwiseAbs().maxCoeff(), f.nearest_mode);
  if (o.frf)
    for (const auto& p : o.frf->peaks)
      fmt::print("  peak at {:.6g} Hz, |x| = {:.4g}, mode{} {}\n", p.frequency_hz, p.amplitude,
                 p.modes.size() > 1 ? "s" : "", fmt::join(p.modes, "+"));
  for (const auto& n : o.notes) fmt::print("note: {}\n", n);
  fmt::print("results: {}\n", dir);
}

}  // namespace

int drive_command(Registry& registry, PluginLoader& plugins, const DriveArgs& args) {
  try {
    Scenario sc = load_scenario(args.scenario, registry, prepare_load(registry, plugins, args));
    if (args.figures) sc.output.figures = *args.figures;
    if (args.figure_size) sc.output.figure_size = *args.figure_size;
    const DriveSpec drive = merged(sc, args);
    const DriveWriters writers = make_drive_writers(sc, registry);
    const Model model = build_model(sc, registry);
    const auto progress = make_progress(args.progress, args.quiet);
    const AssembledSystem system = assemble(model, {}, progress.get());
    auto backend = registry.backend(sc.solver.backend).factory();
    resolve_frequency_band(sc, model, system, *backend, registry, std::cout);
    if (drive.mode) sc.solver.request.modes = std::max(sc.solver.request.modes, *drive.mode);
    const ModalResult modal = solve_system(model, system, sc, *backend, progress.get());
    const DriveOutcome outcome = compute_drive(drive, model.nodes, system.problem, modal);
    const std::string dir = args.out.empty() ? "out/" + sc.name + "_drive" : args.out;
    write_drive_outputs({sc, model, system, modal, drive, outcome, &writers}, dir);
    if (!args.quiet) print_outcome(outcome, drive.force, dir);
    return modal.solver.status == SolveStatus::Converged ? kOk : kNotConverged;
  } catch (const InputError& e) {
    fmt::print(stderr, "{}", e.diagnostics().format());
    fmt::print(stderr, "nothing was run.\n");
    return kInputError;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "chladni: {}\n", e.what());
    return kOutputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chladni: internal error: {}\n", e.what());
    return kInternalError;
  }
}

}  // namespace chladni::cli
