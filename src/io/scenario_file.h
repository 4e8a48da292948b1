// Scenario TOML files (scenarios/*.toml), parsed strictly with toml++.
#pragma once

#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.h"

namespace rfpt {

// A scenario that cannot be used. The message names the file, the key and,
// where the parser knows it, the line: "scenarios/x.toml:12: gains.rfpt_Kc:
// expected a number".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One --set override: a dotted key path and a TOML value
// ("gains.rfpt-maidcr.rfpt_Kc", "-2e6").
struct ScenarioOverride {
  std::string key;
  std::string value;
};

// Parses "key=value"; throws ScenarioError on a malformed assignment.
ScenarioOverride ParseOverride(const std::string& assignment);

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

// The scenario file's TOML with `overrides` applied, serialised by toml++
// (keys sorted, comments dropped): what the file means, not how it is written,
// for a sweep's run ids. Throws ScenarioError on unreadable TOML; the schema is
// LoadScenarioFile's to check.
std::string ResolvedScenarioText(
    const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides = {});

// The folder holding models/, scenarios/ and sweeps/: $RFPTBENCH_DATA_DIR,
// else the installed one next to the binary (bin/../share/rfptbench), else
// the source tree the binary was built from.
std::filesystem::path DataDir();

// `name_or_path` is a path when it ends in ".toml" or contains a '/', else the
// name of a file in DataDir()/scenarios. Throws ScenarioError when it does not
// exist, listing the names.
std::filesystem::path ResolveScenario(const std::string& name_or_path);

// One key of method §9's scenario tables: where it goes ("sensor",
// "actuator", "disturbance" for every term, "disturbance.<type>" for one
// type), its unit and meaning. The parser allows exactly these keys there;
// `rfptbench describe` lists them. Units that depend on the plant name its
// axes' units: "{q}" the position unit (m on a slide, rad on a hinge) and
// "{F}" the force unit (N or N m).
struct ScenarioKeyInfo {
  std::string_view section;
  std::string_view key;
  std::string_view unit;
  std::string_view meaning;
};
std::span<const ScenarioKeyInfo> RobustnessKeys();
// `unit` of a ScenarioKeyInfo with {q} and {F} replaced by `axis`'s units.
std::string UnitFor(std::string_view unit, const AxisInfo& axis);

// A named set of shipped scenarios for -s, or empty: "robustness" (method §9's
// variations of `disturbed`; the one list of them, which --help and the tests
// read).
std::vector<std::string> ScenarioSet(const std::string& name);

// The shipped scenarios' names (sorted), from DataDir()/scenarios/*.toml.
std::vector<std::string> ShippedScenarioNames();

// A file of tuned gains (`rfptbench tune`'s <controller>.toml): only tables
// [gains.<controller>], checked as a scenario's are. Throws ScenarioError
// naming the file, line and key.
using TunedGains = std::map<std::string, GainOverrides, std::less<>>;
TunedGains LoadGainsFile(const std::filesystem::path& file);
// One such file, or every *.toml of a folder (sorted: a gain set twice is set
// by the later file); ScenarioError for an empty folder or a bad file.
TunedGains LoadTunedGainsPath(const std::filesystem::path& path);
// Puts them into `scenario` over its own per-controller gains.
void ApplyTunedGains(const TunedGains& tuned, Scenario& scenario);

}  // namespace rfpt
