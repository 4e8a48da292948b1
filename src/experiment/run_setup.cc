// A run's scenario set up as the commands do.
#include "experiment/run_setup.h"

#include <cstdio>
#include <set>

#include "experiment/load_scenario.h"
#include "io/data_dir.h"

namespace rfpt {

void ApplyDuration(Scenario& scenario, double duration, long max_cycles) {
  ShortenRun(scenario, duration, max_cycles, [&] {
    char msg[400];
    std::snprintf(msg, sizeof(msg),
                  "--duration %g s is longer than scenario %s (%g s): it "
                  "runs only the first T seconds; use --set duration=%g to "
                  "lengthen the scenario itself",
                  duration, scenario.name.c_str(), scenario.duration, duration);
    return std::string(msg);
  });
}

void ApplySeed(Scenario& scenario, const SeedOptions& seeds) {
  if (seeds.seed >= 0) scenario.seed = static_cast<uint64_t>(seeds.seed);
  scenario.replicate = static_cast<uint64_t>(seeds.replicate);
}

Scenario LoadRunScenario(const std::string& name_or_path,
                         const RunSetup& setup) {
  Scenario scenario =
      LoadScenarioFile(ResolveScenario(name_or_path), setup.overrides);
  ApplyDuration(scenario, setup.duration, setup.max_cycles);
  ApplySeed(scenario, setup.seeds);
  if (setup.trace) scenario.trace = *setup.trace;
  return scenario;
}

std::vector<Scenario> LoadRunScenarios(const std::vector<std::string>& names,
                                       const RunSetup& setup,
                                       const TunedGains& tuned) {
  std::vector<std::string> requested;  // a named set stands for its members
  for (const std::string& s : names) {
    const std::vector<std::string> set = ScenarioSet(s);
    if (set.empty()) {
      requested.push_back(s);
    } else {
      requested.insert(requested.end(), set.begin(), set.end());
    }
  }
  std::vector<Scenario> scenarios;
  std::set<std::string> seen;
  for (const std::string& s : requested) {
    scenarios.push_back(LoadRunScenario(s, setup));
    ApplyTunedGains(tuned, scenarios.back());
    if (!seen.insert(scenarios.back().name).second) {
      throw ScenarioError("two scenarios are named \"" + scenarios.back().name +
                          "\"");
    }
  }
  return scenarios;
}

}  // namespace rfpt
