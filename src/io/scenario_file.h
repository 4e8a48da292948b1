// Scenario TOML files (scenarios/*.toml): loading one, parsed strictly, into a
// Scenario with its plant bound.
//
// It also includes, for its callers, the headers of what a scenario file is
// read with: its errors (io/scenario_error.h), --set overrides
// (io/overrides.h), the data directory and name resolution (io/data_dir.h),
// the robustness keys (io/robustness_keys.h) and tuned-gain files
// (io/tuned_gains.h).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "io/data_dir.h"
#include "io/overrides.h"
#include "io/robustness_keys.h"
#include "io/scenario_error.h"
#include "io/tuned_gains.h"
#include "sim/scenario.h"

namespace rfpt {

// Loads a scenario file, applies `overrides` on top of it, and checks
// everything: unknown keys, wrong types, non-finite numbers, non-positive
// masses or duration, a disturbance window outside the run, unknown controllers
// in [gains.<controller>]. The model path is resolved relative to the scenario
// file. Throws ScenarioError.
Scenario LoadScenarioFile(const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides = {});

// The same on the text of a scenario file; `file` names it in messages and
// anchors its relative model path (the fuzz target's entry point).
Scenario ParseScenarioText(std::string_view text,
                           const std::filesystem::path& file,
                           const std::vector<ScenarioOverride>& overrides = {});

}  // namespace rfpt
