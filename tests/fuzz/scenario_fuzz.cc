// libFuzzer target for the scenario, --set, sweep-file and tuned-gains parsers.
//
// The first byte of an input chooses what the rest is:
// - kSweepMode: a sweep file, parsed as sweeps/fuzz.toml (so the shipped
//   relative scenario and gains paths resolve); a small sweep is then resolved
//   (every cell loaded, the run ids) and described as JSON.
// - kGainsMode: a tuned-gains file (`rfptbench tune`'s <controller>.toml),
//   loaded from a scratch file and applied to a shipped scenario, whose gains
//   of every controller are then resolved.
// - anything else: the whole input is the text of a scenario file, optionally
//   followed by a line "#--set" and one `--set` assignment per line, parsed as
//   scenarios/fuzz.toml, then put through what a command does next with a
//   scenario: the gains of every controller, the run-length check, the
//   trajectory and disturbance at a few times.
// The errors the CLI reports as bad input (ScenarioError, ModelError,
// std::invalid_argument) are expected; anything else escaping — another
// exception, a crash, a sanitizer report, a toml++ precondition — is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "control/registry.h"
#include "experiment/load_scenario.h"
#include "plant/mujoco_errors.h"
#include "plant/mujoco_util.h"
#include "sweep/sweep.h"

namespace {

constexpr std::string_view kSetMarker = "\n#--set\n";
// First bytes no scenario file starts with (scripts/fuzz.sh prefixes the
// seeds from sweeps/ and scenarios/tuned/ with them).
constexpr char kSweepMode = '\x01';
constexpr char kGainsMode = '\x02';

void ExerciseSweep(std::string_view text) {
  using namespace rfpt;
  const SweepSpec spec =
      ParseSweepText(text, DataDir() / "sweeps" / "fuzz.toml");
  // Resolving loads a scenario per cell: only small sweeps, to stay fast.
  if (spec.cells() * spec.replicates > 64) return;
  const ResolvedSweep sweep(spec, kDefaultMaxCycles);
  if (sweep.runs().size() != static_cast<size_t>(spec.runs())) {
    __builtin_trap();  // the canonical order lost or made up runs
  }
  for (const SweepRun& r : sweep.runs()) {
    if (sweep.CellValues(r.cell).size() != spec.axes.size()) __builtin_trap();
  }
  (void)sweep.Json();
}

void ExerciseGains(std::string_view text) {
  using namespace rfpt;
  // LoadGainsFile reads a file: one scratch file per process, removed at exit.
  struct ScratchFile {
    std::filesystem::path path;
    ~ScratchFile() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  };
  static const ScratchFile scratch{
      std::filesystem::temp_directory_path() /
      ("rfpt_gains_fuzz_" + std::to_string(::getpid()) + ".toml")};
  const std::filesystem::path& file = scratch.path;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  const TunedGains tuned = LoadTunedGainsPath(file);
  static const Scenario base =
      LoadScenarioFile(DataDir() / "scenarios" / "disturbed.toml");
  Scenario s = base;
  ApplyTunedGains(tuned, s);
  for (const ControllerDefinition* c : AllControllers()) {
    try {
      s.GainsFor(c->name);
    } catch (const std::invalid_argument&) {
    }
  }
}

void Exercise(std::string_view input) {
  using namespace rfpt;
  if (!input.empty() && input.front() == kSweepMode)
    return ExerciseSweep(input.substr(1));
  if (!input.empty() && input.front() == kGainsMode)
    return ExerciseGains(input.substr(1));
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
  for (const ControllerDefinition* c : AllControllers()) {
    try {
      s.GainsFor(c->name);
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
  // io/toml_parse.h keeps its preconditions as checks, "[}" would be an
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
