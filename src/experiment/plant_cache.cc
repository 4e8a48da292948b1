// Plant loading with a process-wide cache (LoadPlantShared).
#include "experiment/plant_cache.h"

#include <map>
#include <mutex>

#include "plants/registry.h"

namespace rfpt {

std::shared_ptr<const PlantModel> LoadPlantShared(
    const std::filesystem::path& model) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, std::weak_ptr<const PlantModel>> cache;
  std::error_code ec;
  std::filesystem::path key = std::filesystem::weakly_canonical(model, ec);
  if (ec) key = model;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto plant = cache[key].lock()) return plant;
  std::shared_ptr<const PlantModel> plant = LoadPlant(model);
  cache[key] = plant;
  return plant;
}

}  // namespace rfpt
