#pragma once
// The result directory of `chladni drive`, written atomically (output_directory.hpp):
// eigenvalues.csv, summary.json, response.vtu and response/*.csv (the response fields in a mode's
// formats, unless `output.vtk` / `output.mode_csv` say no), figures/ (response as seed gray and
// sand, the motion as a GIF, the nearest modes, the FRF plot), frf.csv over a range, and
// index.html.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "chladni/assembler.hpp"
#include "chladni/drive_run.hpp"
#include "chladni/model.hpp"
#include "chladni/output_writer.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

/// The scenario's `output.writers`, by type, made before the solve as `chladni run` does, so that
/// a writer that cannot be made fails before it costs anything.
using DriveWriters = std::vector<std::pair<std::string, std::unique_ptr<OutputWriter>>>;
DriveWriters make_drive_writers(const Scenario& scenario, const Registry& registry);

struct DriveRun {
  const Scenario& scenario;
  const Model& model;
  const AssembledSystem& system;
  const ModalResult& modal;
  const DriveSpec& drive;
  const DriveOutcome& outcome;
  const DriveWriters* writers = nullptr;  ///< run on the modes, as `chladni run` runs them
};

/// Honours the scenario's `output:` as `chladni run` does: figures none | chladni | all (all adds
/// a surface of each response's amplitude), figure_size, vtk (response.vtu), mode_csv
/// (response/*.csv) and writers. Throws std::runtime_error naming a file that could not be
/// written.
void write_drive_outputs(const DriveRun& run, const std::string& out_dir);

}  // namespace chladni
