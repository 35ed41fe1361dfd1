#pragma once
// What a finished solve hands to the writers and figure makers of the layers above.
#include <functional>
#include <string>

#include "chladni/assembler.hpp"
#include "chladni/modal_analysis.hpp"
#include "chladni/model.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

/// Everything a finished solve produced, for writers and figure makers.
struct RunData {
  const Scenario& scenario;
  const Model& model;
  const AssembledSystem& system;
  const ModalResult& modal;
};

/// What an output writer plugin sees of a run.
inline WriterRun writer_view(const RunData& run) {
  return {run.scenario.name,  run.scenario.file, run.model.nodes,
          run.system.problem, run.modal.modes,   run.modal.vectors};
}

/// Draws figures (or writes other files) into a directory.
using FigureMaker = std::function<void(const RunData&, const std::string& dir)>;

}  // namespace chladni
