// A run's scenario as `run`, `compare` (and the Python module) set it up: the
// file loaded with the --set overrides, shortened to a duration, seeded, and
// for compare a list of names (named sets standing for their members) with
// tuned gains over their own.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/overrides.h"
#include "io/scenario_file.h"
#include "io/tuned_gains.h"
#include "sim/scenario.h"

namespace rfpt {

// A duration T on a loaded scenario: only its first T seconds (refused when T
// is longer than the scenario, whose windows and disturbance were written for
// its own length; `--set duration=T` lengthens it). T = 0 keeps the
// scenario's. Then checks 1 ≤ N ≤ max_cycles (std::invalid_argument).
void ApplyDuration(Scenario& scenario, double duration, long max_cycles);

// The keys of every random stream (method §9): a seed instead of the
// scenario's `seed` and a replicate number.
struct SeedOptions {
  long long seed = -1;  // -1: the scenario's
  long long replicate = 0;
};
void ApplySeed(Scenario& scenario, const SeedOptions& seeds);

// What every run of a command shares.
struct RunSetup {
  std::vector<ScenarioOverride> overrides;  // --set, in order
  double duration = 0;                      // 0: each scenario's own
  long max_cycles = kDefaultMaxCycles;
  SeedOptions seeds;
  std::optional<TraceFormat> trace;  // over each scenario's `trace` key
};

// One scenario (a shipped name or a .toml path) with `setup` applied; throws
// ScenarioError or std::invalid_argument.
Scenario LoadRunScenario(const std::string& name_or_path,
                         const RunSetup& setup);

// Several, in order: a named set (data_dir.h's ScenarioSet) stands for its
// members; `tuned` goes over each one's own gains; each named apart from the
// others (data_dir.h's DistinctScenarioNames: two user files "nominal.toml"
// become "a/nominal" and "b/nominal"); the same file twice is refused.
std::vector<Scenario> LoadRunScenarios(const std::vector<std::string>& names,
                                       const RunSetup& setup,
                                       const TunedGains& tuned = {});

}  // namespace rfpt
