// Tuned-gain files (`rfptbench tune`'s <controller>.toml): reading one or a
// folder of them, and putting them into a scenario.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "io/scenario_error.h"
#include "sim/scenario.h"

namespace rfpt {

// A file of tuned gains: only tables [gains.<controller>], checked as a
// scenario's are. Throws ScenarioError naming the file, line and key.
using TunedGains = std::map<std::string, GainOverrides, std::less<>>;
TunedGains LoadGainsFile(const std::filesystem::path& file);
// One such file, or every *.toml of a folder (sorted); ScenarioError for an
// empty folder, a bad file, or one gain set by two files.
TunedGains LoadTunedGainsPath(const std::filesystem::path& path);
// Puts them into `scenario` over its own per-controller gains.
void ApplyTunedGains(const TunedGains& tuned, Scenario& scenario);

}  // namespace rfpt
