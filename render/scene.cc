// The model a plant is drawn with: its physics file inside its render scene.
#include "render/scene.h"

#include "plants/registry.h"
#include "render/render_error.h"

namespace rfpt::render {

std::filesystem::path ScenePath(const std::filesystem::path& model) {
  return model.parent_path() /
         (model.stem().string() + "_scene" + model.extension().string());
}

std::shared_ptr<const PlantModel> LoadScene(
    std::shared_ptr<const PlantModel> plant) {
  const std::filesystem::path scene = ScenePath(plant->path());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scene, ec)) return plant;
  std::shared_ptr<const PlantModel> drawn;
  try {
    drawn = LoadPlant(scene);
  } catch (const std::exception& e) {
    throw RenderError(std::string("the render scene: ") + e.what());
  }
  if (drawn->type_name() != plant->type_name() ||
      drawn->dof() != plant->dof()) {
    throw RenderError(
        scene.string() + ": is a scene of plant " + drawn->type_name() +
        " with " + std::to_string(drawn->dof()) + " axes, not of " +
        plant->type_name() + " with " + std::to_string(plant->dof()) + " (" +
        plant->path().string() + ")");
  }
  return drawn;
}

}  // namespace rfpt::render
