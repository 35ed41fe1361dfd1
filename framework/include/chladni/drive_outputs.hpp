#pragma once
// The result directory of `chladni drive`, written atomically (output_directory.hpp):
// eigenvalues.csv, summary.json, response.vtu and response/*.csv (the response fields in a mode's
// formats), figures/ (response as seed gray and sand, the motion as a GIF, the nearest modes, the
// FRF plot), frf.csv over a range, and index.html.
#include <string>

#include "chladni/assembler.hpp"
#include "chladni/drive_run.hpp"
#include "chladni/model.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

struct DriveRun {
  const Scenario& scenario;
  const Model& model;
  const AssembledSystem& system;
  const ModalResult& modal;
  const DriveSpec& drive;
  const DriveOutcome& outcome;
};

/// Throws std::runtime_error naming a file that could not be written.
void write_drive_outputs(const DriveRun& run, const std::string& out_dir, bool figures);

}  // namespace chladni
