// Loading a scenario file: the first pass, the model's plant, the second pass.
#include "experiment/load_scenario.h"

#include <memory>

#include "experiment/plant_cache.h"
#include "plant/mujoco_util.h"

namespace rfpt {

Scenario LoadPlantAndBind(const ParsedScenario& parsed) {
  std::shared_ptr<const PlantModel> plant;
  try {
    plant = LoadPlantShared(parsed.model());
  } catch (const ModelError& e) {
    parsed.FailModel(e.what());
  }
  return BindPlant(parsed, std::move(plant));
}

Scenario LoadScenarioFile(const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides) {
  return LoadPlantAndBind(ReadScenarioFile(file, overrides));
}

Scenario ParseScenarioText(std::string_view text,
                           const std::filesystem::path& file,
                           const std::vector<ScenarioOverride>& overrides) {
  return LoadPlantAndBind(ReadScenarioText(text, file, overrides));
}

}  // namespace rfpt
