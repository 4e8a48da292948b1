// A scenario file loaded: both passes of io/scenario_file.h with the model
// file's plant between them (from the plant registry, through the
// process-wide cache of experiment/plant_cache.h). Here rather than in io/,
// which does not link the plants.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "io/scenario_file.h"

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

// The second pass with parsed.model()'s plant (shared through the cache); a
// model that cannot be loaded is a ScenarioError at the `model` key.
Scenario LoadPlantAndBind(const ParsedScenario& parsed);

}  // namespace rfpt
