// A run's scenario set up as the commands do.
#include "experiment/run_setup.h"

#include <cstdio>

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

namespace {

// `file` loaded (named by its ScenarioNameOf) with `setup` applied.
Scenario LoadWithSetup(const std::filesystem::path& file,
                       const RunSetup& setup) {
  Scenario scenario = LoadScenarioFile(file, setup.overrides);
  ApplyDuration(scenario, setup.duration, setup.max_cycles);
  ApplySeed(scenario, setup.seeds);
  if (setup.trace) scenario.trace = *setup.trace;
  return scenario;
}

}  // namespace

Scenario LoadRunScenario(const std::string& name_or_path,
                         const RunSetup& setup) {
  return LoadWithSetup(ResolveScenario(name_or_path), setup);
}

std::vector<Scenario> LoadRunScenarios(const std::vector<std::string>& names,
                                       const RunSetup& setup,
                                       const TunedGains& tuned) {
  std::vector<std::filesystem::path> files;  // a named set: its members
  for (const std::string& s : names) {
    const std::vector<std::string> set = ScenarioSet(s);
    if (set.empty()) {
      files.push_back(ResolveScenario(s));
    } else {
      for (const std::string& member : set)
        files.push_back(ResolveScenario(member));
    }
  }
  // Named apart before any is loaded: two of one name fail at once.
  const std::vector<std::string> distinct = DistinctScenarioNames(files);
  std::vector<Scenario> scenarios;
  for (size_t i = 0; i < files.size(); ++i) {
    scenarios.push_back(LoadWithSetup(files[i], setup));
    scenarios.back().name = distinct[i];
    ApplyTunedGains(tuned, scenarios.back());
  }
  return scenarios;
}

}  // namespace rfpt
