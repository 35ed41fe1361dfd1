#pragma once
// The result directory of `chladni fit`: fit.json (fitted, uncertainty, pairs and the rest),
// summary.json (the scenario and the same result), fit.png (measured against model frequencies),
// written atomically (output_directory.hpp).
#include <string>

#include "chladni/fit_study.hpp"
#include "chladni/scenario.hpp"

namespace chladni {

void write_fit_outputs(const FitOutcome& fit, const Scenario& scenario, const FitRequest& request,
                       const std::string& out_dir);

}  // namespace chladni
