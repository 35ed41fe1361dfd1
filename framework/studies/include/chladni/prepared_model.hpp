#pragma once
// The one preparation every study makes before it solves: the memory guard on the size the
// scenario declares, the model, the guard again on the size the model really has, and the
// assembled pencil. `chladni run`, `check`, `drive`, `sweep` (each point) and the tests all go
// through it, so none of them can skip the guard.
#include "chladni/assembler.hpp"
#include "chladni/model.hpp"
#include "chladni/progress.hpp"
#include "chladni/registry.hpp"
#include "chladni/scenario.hpp"
#include "chladni/solver_backend.hpp"

namespace chladni {

struct PreparedModel {
  Model model;
  AssembledSystem system;
  double build_seconds = 0;     ///< both guards and the model
  double assembly_seconds = 0;  ///< the pencil
};

struct PrepareOptions {
  /// Assemble only the rows the backend owns (a distributed solve); false: the whole pencil,
  /// for a study that works on all of it (the driven response).
  bool backend_rows = true;
  /// Sees the phase "assembly"; nullptr: nobody is watching.
  ProgressReporter* progress = nullptr;
};

/// The memory guard on the scenario's declared size (its node sources' nodes), before anything
/// is built. Throws InputError, naming the largest node source, when it cannot fit.
void check_declared_size(const Scenario& scenario, const Registry& registry,
                         const SolverBackend& backend);

/// check_declared_size(), build_model() within the node limit, the guard on the built model's
/// size, then assembly. Throws InputError for every problem on the way.
PreparedModel prepare_model(const Scenario& scenario, const Registry& registry,
                            SolverBackend& backend, const PrepareOptions& options = {});

}  // namespace chladni
