#pragma once
// A scenario solved as `chladni run` solves it with a frequency band: loaded, assembled, the band
// resolved into a count of modes by inertia, then solved (studies tests only).
#include <sstream>
#include <string>

#include "chladni/frequency_band.hpp"
#include "support.hpp"

namespace chladni::test {

inline ModalResult solve_with_band(const std::string& yaml, LoadOptions opts = {}) {
  const Registry& registry = builtin_registry();
  Scenario sc = load_scenario_text(yaml, "band.yaml", registry, with_study_sections(opts));
  const Model model = build_model(sc, registry);
  const AssembledSystem system = assemble(model);
  auto backend = registry.backend(sc.solver.backend).factory();
  std::ostringstream log;
  resolve_frequency_band(sc, model, system, *backend, registry, log);
  return solve_system(model, system, sc, *backend);
}

}  // namespace chladni::test
