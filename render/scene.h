// The model a plant is drawn with. A plant's model file holds only its physics;
// <stem>_scene.xml next to it includes that file and adds what only a video
// needs (floor, rails, lights, the camera, ghosts, and the bodies' blocks as
// mocap bodies display<i>). The renderer loads the scene, episodes never do.
#pragma once

#include <filesystem>
#include <memory>

#include "plant/plant.h"

namespace rfpt::render {

// models/NAME.xml → models/NAME_scene.xml.
std::filesystem::path ScenePath(const std::filesystem::path& model);

// The plant loaded from its scene file, checked to be the same plant type with
// the same joints; the plant itself when it has no scene file (a user's model
// with its own geoms still renders). Throws RenderError naming the scene file.
std::shared_ptr<const PlantModel> LoadScene(
    std::shared_ptr<const PlantModel> plant);

}  // namespace rfpt::render
