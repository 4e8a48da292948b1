// Plant loading with a process-wide cache: one PlantModel per model file
// while anyone holds it.
#pragma once

#include <filesystem>
#include <memory>

#include "plant/plant.h"

namespace rfpt {

// LoadPlant(model), shared: the scenarios of a compare (or the cells of a
// sweep) that name one model file share its read-only mjModel. Thread-safe;
// throws what LoadPlant throws (ModelError).
std::shared_ptr<const PlantModel> LoadPlantShared(
    const std::filesystem::path& model);

}  // namespace rfpt
