// libFuzzer target for the scenario parser and the --set parser.
//
// An input is the text of a scenario file, optionally followed by a line
// "#--set" and one `--set` assignment per line. It is parsed as the file
// scenarios/fuzz.toml (so the shipped relative model paths resolve), then put
// through what a command does next with a scenario: the gains of every
// controller, the run-length check, the trajectory and disturbance at a few
// times. The errors the CLI reports as bad input (ScenarioError, ModelError,
// std::invalid_argument) are expected; anything else escaping — another
// exception, a crash, a sanitizer report, a toml++ precondition — is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "control/registry.h"
#include "io/scenario_file.h"
#include "plant/mujoco_errors.h"
#include "plant/mujoco_util.h"

namespace {

constexpr std::string_view kSetMarker = "\n#--set\n";

void Exercise(std::string_view input) {
  using namespace rfpt;
  std::string_view text = input;
  std::vector<ScenarioOverride> overrides;
  if (const size_t at = input.find(kSetMarker); at != std::string_view::npos) {
    text = input.substr(0, at);
    std::string_view rest = input.substr(at + kSetMarker.size());
    while (!rest.empty()) {
      const size_t nl = rest.find('\n');
      overrides.push_back(ParseOverride(std::string(rest.substr(0, nl))));
      rest = nl == std::string_view::npos ? "" : rest.substr(nl + 1);
    }
  }
  const Scenario s =
      ParseScenarioText(text, DataDir() / "scenarios" / "fuzz.toml", overrides);
  CheckRunLength(s, kDefaultMaxCycles);
  for (const ControllerInfo& c : AllControllers()) {
    try {
      s.GainsFor(c.name);
    } catch (const std::invalid_argument&) {
    }
  }
  for (double t : {0.0, s.duration / 2, s.duration}) {
    const NominalState n = s.nominal.At(t);
    const AxisVector f = s.disturbance.At(t);
    if (n.q.size() != s.plant->dof() || f.size() != s.plant->dof()) {
      __builtin_trap();  // the parser let a trajectory of the wrong size pass
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rfpt::InstallMujocoErrorHandlers();
  // This build compiles toml++'s parser header-only, with NDEBUG: unless
  // io/scenario_file.cc keeps its preconditions as checks, "[}" would be an
  // assumption broken (undefined behaviour) rather than this error.
  try {
    rfpt::ParseScenarioText("[}", "precondition.toml");
  } catch (const rfpt::ScenarioError& e) {
    if (std::string_view(e.what()).find("the parser's check") !=
        std::string_view::npos) {
      return 0;
    }
    std::fprintf(stderr,
                 "scenario_fuzz: \"[}\" gave \"%s\", not the "
                 "precondition's error\n",
                 e.what());
  }
  __builtin_trap();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    Exercise(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const rfpt::ScenarioError&) {
  } catch (const rfpt::ModelError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
