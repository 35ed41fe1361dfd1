#pragma once
// The scenario sections the studies own: `sweep:` (chladni sweep) and `drive:` (chladni drive).
// The scenario reader knows neither by name; they reach it through LoadOptions::sections.
#include "chladni/drive_spec.hpp"
#include "chladni/scenario.hpp"
#include "chladni/scenario_loader.hpp"
#include "chladni/sweep_spec.hpp"

namespace chladni {

/// Adds the `drive:` and `sweep:` readers.
void register_study_sections(ScenarioSections& sections);

/// The study sections, registered once; what every command of the chladni program loads with.
const ScenarioSections& study_sections();

/// `options` with the study sections added (a scenario with `sweep:` or `drive:` then loads).
LoadOptions with_study_sections(LoadOptions options = {});

/// The scenario's `drive:` or `sweep:` section; nullptr when it has none.
const DriveSpec* drive_section(const Scenario& scenario);
const SweepSpec* sweep_section(const Scenario& scenario);

}  // namespace chladni
