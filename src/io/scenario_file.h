// Scenario TOML files (scenarios/*.toml), read in two passes. The first
// (ReadScenario*) needs no plant and no MuJoCo: the strict TOML read and every
// check that the plant does not decide. The second (BindPlant) binds the plant
// the caller supplies and reads what depends on it: N, the axis names, the
// parameter keys, the timestep. Loading the model file's plant and both passes
// at once is experiment/load_scenario.h's (the layer that links the plants).
//
// It also includes, for its callers, the headers of what a scenario file is
// read with: its errors (io/scenario_error.h), --set overrides
// (io/overrides.h), the data directory and name resolution (io/data_dir.h),
// the robustness keys (io/robustness_keys.h) and tuned-gain files
// (io/tuned_gains.h).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/data_dir.h"
#include "io/overrides.h"
#include "io/robustness_keys.h"
#include "io/scenario_error.h"
#include "io/tuned_gains.h"
#include "plant/plant.h"
#include "sim/scenario.h"

namespace rfpt {

// A scenario file after the first pass: its plant-independent values, checked,
// and what the second pass reads (the parsed TOML with its source positions,
// the keys --set gave), shared read-only between copies.
class ParsedScenario {
 public:
  struct Source;  // the parsed table and the --set keys (scenario_file.cc)

  ParsedScenario(std::shared_ptr<const Source> source, Scenario values,
                 std::filesystem::path model)
      : source_(std::move(source)),
        values_(std::move(values)),
        model_(std::move(model)) {}

  // The values read so far (no plant; per-axis sections empty).
  const Scenario& values() const { return values_; }
  const std::filesystem::path& file() const { return values_.source; }
  // The model file, resolved relative to the scenario file.
  const std::filesystem::path& model() const { return model_; }
  const Source& source() const { return *source_; }
  // Throws ScenarioError "file:line: model: <problem>", for a model file that
  // cannot be loaded.
  [[noreturn]] void FailModel(const std::string& problem) const;

 private:
  std::shared_ptr<const Source> source_;
  Scenario values_;
  std::filesystem::path model_;
};

// The first pass on a scenario file with `overrides` applied on top: unknown
// top-level keys, wrong types, non-finite numbers, a missing model, a
// non-positive duration, [gains] (unknown controllers and gains), [metrics],
// the plant-independent keys of [sensor], [actuator] and [plant]. Throws
// ScenarioError.
ParsedScenario ReadScenarioFile(
    const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides = {});

// The same on the text of a scenario file; `file` names it in messages and
// anchors its relative model path.
ParsedScenario ReadScenarioText(
    std::string_view text, const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides = {});

// The second pass: `plant` (the one of parsed.model()) bound, and what it
// decides checked: [plant] scale, the duration against the timestep,
// [nominal]'s axes, the disturbances, the per-axis keys of [sensor] and
// [actuator], [initial_model]. Throws ScenarioError naming the file, line and
// key as the first pass does.
Scenario BindPlant(const ParsedScenario& parsed,
                   std::shared_ptr<const PlantModel> plant);

}  // namespace rfpt
