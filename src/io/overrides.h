// --set overrides: "key=value" assignments on top of a scenario file, and the
// dotted key paths they address.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/scenario_error.h"

namespace rfpt {

// One --set override: a dotted key path and a TOML value
// ("gains.rfpt-maidcr.rfpt_Kc", "-2e6").
struct ScenarioOverride {
  std::string key;
  std::string value;
};

// Parses "key=value"; throws ScenarioError on a malformed assignment.
ScenarioOverride ParseOverride(const std::string& assignment);

// "a.b.c" as {"a", "b", "c"} (empty parts kept).
std::vector<std::string> SplitKey(const std::string& key);

// A key as an override reads it: a part of digits before the last picks an
// array element by its number, so disturbance.01.t0 is disturbance.1.t0.
std::string CanonicalKey(const std::string& key);

// The scenario file's TOML with `overrides` applied, serialised by toml++
// (keys sorted, comments dropped): what the file means, not how it is written,
// for a sweep's run ids. Throws ScenarioError on unreadable TOML; the schema is
// LoadScenarioFile's to check.
std::string ResolvedScenarioText(
    const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides = {});

}  // namespace rfpt
