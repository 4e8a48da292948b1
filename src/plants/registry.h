// The plant registry: every plant type rfptbench knows, and the loader that
// turns a model file into the right PlantModel. Adding a plant is a new MJCF,
// a folder under src/plants/, its scenarios and one line in registry.cc.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string_view>

#include "plant/plant.h"

namespace rfpt {

struct PlantType {
  std::string_view name;  // the model file's <custom><text name="rfpt_plant">
  std::string_view description;  // one line
  std::string_view method;      // where the method describes it, e.g. "§1–2"
  std::string_view model_file;  // the shipped physics file under models/
  std::string_view
      scenario_prefix;  // its shipped scenarios: <prefix>nominal, …
  std::shared_ptr<const PlantModel> (*build)(MjModelPtr model,
                                             const std::filesystem::path& path);
};

std::span<const PlantType> AllPlants();
const PlantType* FindPlant(std::string_view name);
// The entry for `name`; throws std::invalid_argument naming the unknown plant
// and the known ones.
const PlantType& PlantNamed(std::string_view name);

// Loads and checks an MJCF file: compiles it, reads which plant it is from
// its <custom><text name="rfpt_plant" data="…"/>, and builds that plant; a
// file without the tag, or tagged "rigid", is method §13's generic plant.
// Throws ModelError naming `path` and the problem, on one line.
std::shared_ptr<const PlantModel> LoadPlant(const std::filesystem::path& path);

}  // namespace rfpt
