// chladni: vibration modes and Chladni figures of fabric, wire, beams and springs.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdlib>

#include "backend_arguments.hpp"
#include "chladni/plugin_loader.hpp"
#include "chladni/registry.hpp"
#include "commands.hpp"
#include "drive_command.hpp"
#include "module_path.hpp"
#include "register_builtin.hpp"
#include "sweep_command.hpp"

namespace {

void add_scenario_options(CLI::App* cmd, chladni::cli::ScenarioArgs& a) {
  cmd->add_option("scenario", a.scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--set", a.set, "Override a named scenario parameter: NAME=VALUE (repeatable)");
  cmd->add_option("--backend", a.backend, "Solver backend (see `chladni list`)");
  cmd->add_option("--modes", a.modes, "Number of lowest modes to compute");
  cmd->add_option("--basis", a.basis,
                  "Basis within clusters of repeated eigenvalues: canonical (default) or solver")
      ->check(CLI::IsMember({"canonical", "solver"}));
}

// Plugins on CHLADNI_PLUGIN_PATH are loaded for every command, after the command line is parsed
// (so --help and --version work whatever the path holds).
bool load_environment_plugins(chladni::PluginLoader& plugins, chladni::Registry& registry) {
  const char* path = std::getenv("CHLADNI_PLUGIN_PATH");
  if (!path) return true;
  try {
    plugins.load_search_path(path, registry);
    return true;
  } catch (const chladni::PluginError& e) {
    fmt::print(stderr, "chladni: {} (from CHLADNI_PLUGIN_PATH)\n", e.what());
    return false;
  }
}

// The backends of the run-time modules become known by name; a module is opened only when its
// backend is chosen (prepare_load) or listed (list_command).
bool add_modules(chladni::PluginLoader& plugins, chladni::Registry& registry) {
  try {
    plugins.add_modules(chladni::cli::module_path(), registry);
    return true;
  } catch (const chladni::PluginError& e) {
    fmt::print(stderr, "chladni: {} (from CHLADNI_MODULE_PATH)\n", e.what());
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace chladni;
  Registry registry;
  try {
    register_builtin(registry);
  } catch (const std::exception& e) {
    fmt::print(stderr, "chladni: internal error while registering built-ins: {}\n", e.what());
    return cli::kInternalError;
  }

  CLI::App app{"chladni: vibration modes and Chladni figures of fabric, wire, beams and springs"};
  app.set_version_flag("--version", std::string("chladni ") + CHLADNI_VERSION);
  app.require_subcommand(1);

  cli::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "Solve a scenario and write its results");
  add_scenario_options(run_cmd, run);
  run_cmd->add_option("--out", run.out, "Output directory (default: out/<scenario name>)");
  run_cmd->add_option("--figures", run.figures, "Figures to draw: none, chladni or all")
      ->check(CLI::IsMember({"none", "chladni", "all"}));
  run_cmd->add_option("--figure-size", run.figure_size, "Figure size in pixels")
      ->check(CLI::Range(64, 4096));
  run_cmd
      ->add_option("--animate", run.animate,
                   "Also animate these modes superposed, e.g. --animate 2,3")
      ->delimiter(',');
  run_cmd->add_flag("--quiet,-q", run.quiet, "Do not print the table of modes");
  run_cmd->add_flag("--progress", run.progress,
                    "Show progress also when stderr is not a terminal (on a terminal it is shown)");

  cli::DriveArgs drive;
  auto* drive_cmd = app.add_subcommand(
      "drive", "Response to a harmonic force: fields, figures and FRF (docs/driven-response.md)");
  add_scenario_options(drive_cmd, drive);
  drive_cmd->add_option("--out", drive.out,
                        "Output directory (default: out/<scenario name>_drive)");
  drive_cmd->add_option("--at", drive.at,
                        "Drive point X,Y: fractions of the lattice's width and height");
  drive_cmd->add_option("--node", drive.node, "Drive node: global 1-based id or lattice(i,j)");
  drive_cmd->add_option("--lattice", drive.lattice,
                        "Lattice of --at and --probe (default: the first)");
  drive_cmd->add_option("--probe", drive.probes, "Extra FRF point X,Y (repeatable)");
  drive_cmd
      ->add_option("--frequency-hz", drive.frequency_hz,
                   "Drive frequencies [Hz], e.g. 4.2 or 1,2,3")
      ->delimiter(',');
  drive_cmd->add_option("--mode", drive.mode, "Drive at the N-th eigenfrequency")
      ->check(CLI::PositiveNumber);
  drive_cmd->add_option("--frequency-range", drive.frequency_range,
                        "FRF over FMIN:FMAX:COUNT [Hz]");
  drive_cmd
      ->add_option("--zeta", drive.zeta,
                   "Damping ratio: structural loss factor 2*zeta (default 0.01)")
      ->check(CLI::Range(0.0, 0.999));
  drive_cmd->add_option("--rayleigh", drive.rayleigh, "Rayleigh damping A,B: C = A M + B K");
  drive_cmd->add_option("--method", drive.method, "modal, direct or auto (default)")
      ->check(CLI::IsMember({"modal", "direct", "auto"}));
  drive_cmd->add_option("--force", drive.force, "Force amplitude [N] (default 1)")
      ->check(CLI::PositiveNumber);
  drive_cmd->add_flag("--no-residual-correction", drive.no_residual_correction,
                      "Modal method: leave out the modes not computed (no residual correction)");
  drive_cmd
      ->add_option("--residual-terms", drive.residual_terms,
                   "Modal method: terms of the residual series (default 10; 1 = static only)")
      ->check(CLI::Range(1, 50));
  drive_cmd->add_option("--figures", drive.figures, "Figures: none, chladni or all")
      ->check(CLI::IsMember({"none", "chladni", "all"}));
  drive_cmd->add_option("--figure-size", drive.figure_size, "Figure size in pixels")
      ->check(CLI::Range(64, 4096));

  cli::SweepArgs sweep;
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "Solve a scenario over a grid or zip of parameter values and track its modes");
  add_scenario_options(sweep_cmd, sweep);
  sweep_cmd->add_option("--over", sweep.over,
                        "Sweep NAME over VALUES: 1,10,100 | FROM:TO:STEP | lin:FROM:TO:COUNT | "
                        "log:FROM:TO:COUNT (repeatable; replaces the scenario's sweep.over)");
  sweep_cmd->add_option("--combine", sweep.combine, "grid (every combination) or zip")
      ->check(CLI::IsMember({"grid", "zip"}));
  sweep_cmd->add_option("--out", sweep.out,
                        "Output directory (default: out/<scenario name>_sweep)");
  sweep_cmd
      ->add_option("--jobs,-j", sweep.jobs,
                   "Points solved at once on this process "
                   "(default: the cores, divided among MPI processes)")
      ->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--figures", sweep.figures, "Figures of each point: none, chladni or all")
      ->check(CLI::IsMember({"none", "chladni", "all"}));
  sweep_cmd->add_option("--figure-size", sweep.figure_size, "Figure size in pixels")
      ->check(CLI::Range(64, 4096));
  sweep_cmd->add_flag("--no-reuse", sweep.no_reuse,
                      "Start every point afresh (no reused factorization analysis or start modes)");
  sweep_cmd->add_flag("--dry-run", sweep.dry_run, "List the points and exit");
  sweep_cmd->add_flag("--quiet,-q", sweep.quiet, "No progress output");

  cli::ScenarioArgs check;
  auto* check_cmd = app.add_subcommand("check", "Validate a scenario and report every error");
  add_scenario_options(check_cmd, check);

  bool list_json = false;
  auto* list_cmd = app.add_subcommand("list", "List components and backends with their parameters");
  list_cmd->add_flag("--json", list_json, "Machine-readable output");

  // PETSc-style options (-eps_tol 1e-12) would be rejected by CLI11; they go to the backend.
  run.backend_arguments = cli::take_backend_arguments(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : cli::kInputError;
  }
  PluginLoader plugins;
  if (!load_environment_plugins(plugins, registry) || !add_modules(plugins, registry))
    return cli::kInputError;
  if (*run_cmd) return cli::run_command(registry, plugins, run);
  if (*drive_cmd && run.backend_arguments.empty())
    return cli::drive_command(registry, plugins, drive);
  if (*sweep_cmd && run.backend_arguments.empty())
    return cli::sweep_command(registry, plugins, sweep);
  if (!run.backend_arguments.empty()) {
    fmt::print(stderr, "chladni: backend options such as {} apply to `chladni run` only\n",
               run.backend_arguments.front());
    return cli::kInputError;
  }
  if (*check_cmd) return cli::check_command(registry, plugins, check);
  return cli::list_command(registry, plugins, list_json);
}
