// Shared test helpers: the shipped files and temporary variants of them, the
// registry's plants and their test expectations.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/load_scenario.h"
#include "plants/expectations.h"
#include "plants/registry.h"

namespace rfpt::testing_util {

inline std::filesystem::path DataDir() { return RFPT_DEFAULT_DATA_DIR; }
inline std::filesystem::path ShippedModel(
    const std::string& file = "coupled_vdp.xml") {
  return DataDir() / "models" / file;
}
// A shipped scenario by name, e.g. "disturbed", "chain3-nominal".
inline Scenario ShippedScenario(const std::string& name) {
  return LoadScenarioFile(DataDir() / "scenarios" / (name + ".toml"));
}

// Every plant of the registry (src/plants/registry.h) with its nominal and
// disturbed scenarios: the generic suites run over all of them.
struct PlantCase {
  std::string plant;
  std::string model;
  std::string nominal;
  std::string disturbed;
};
inline std::vector<PlantCase> AllPlantCases() {
  std::vector<PlantCase> cases;
  for (const PlantType& t : AllPlants()) {
    const std::string prefix(t.scenario_prefix);
    cases.push_back({std::string(t.name), std::string(t.model_file),
                     prefix + "nominal", prefix + "disturbed"});
  }
  return cases;
}
// The van der Pol plants only (eq. 1 and its oracle), as their expectations
// say (tests/plants/).
inline std::vector<PlantCase> VdpPlantCases() {
  std::vector<PlantCase> cases;
  for (const PlantCase& p : AllPlantCases()) {
    if (ExpectationsOf(p.plant).eq1) cases.push_back(p);
  }
  return cases;
}

// MuJoCo warnings fail the running test (test_main.cc) unless one of these
// is alive: for the tests that provoke them on purpose.
int& AllowedMujocoWarnings();
class ScopedAllowMujocoWarnings {
 public:
  ScopedAllowMujocoWarnings() { ++AllowedMujocoWarnings(); }
  ~ScopedAllowMujocoWarnings() { --AllowedMujocoWarnings(); }
};

inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A per-test scratch folder under the build tree, emptied on creation.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(RFPT_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path WriteFile(const std::filesystem::path& p,
                                       const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
  return p;
}

// `text` with the first occurrence of `from` replaced by `to`; throws if
// absent.
inline std::string ReplaceOnce(std::string text, const std::string& from,
                               const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos)
    throw std::runtime_error("test fixture: no '" + from + "'");
  return text.replace(pos, from.size(), to);
}

// A shipped scenario's text with `extra` appended (and `from` replaced by `to`
// when given), parsed as if it were the file scenarios/<as>.toml next to it,
// so its model path resolves and messages name <as>.toml.
inline Scenario ShippedScenarioWith(const std::string& base,
                                    const std::string& extra,
                                    const std::string& as,
                                    const std::string& from = "",
                                    const std::string& to = "") {
  const std::filesystem::path dir = DataDir() / "scenarios";
  std::string text = ReadFile(dir / (base + ".toml"));
  if (!from.empty()) text = ReplaceOnce(text, from, to);
  return ParseScenarioText(text + "\n" + extra, dir / (as + ".toml"));
}

// ShippedScenarioWith's error message, or "(parsed without error)".
inline std::string ShippedScenarioErrorWith(const std::string& base,
                                            const std::string& extra,
                                            const std::string& as) {
  try {
    ShippedScenarioWith(base, extra, as);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(parsed without error)";
}

}  // namespace rfpt::testing_util
