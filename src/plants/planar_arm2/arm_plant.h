// The MuJoCo plant of method §8.2: `planar_arm2`, a two-link arm under
// gravity. Θ_true is computed from the compiled model (body masses, centres of
// mass, inertias, joint damping, gravity), never typed in; the engine writes
// every force itself, so the passive hook adds nothing.
#pragma once

#include <filesystem>
#include <memory>

#include "plant/plant.h"

namespace rfpt {

// Builds the arm from a compiled model; throws ModelError naming `path` and
// the first way the model differs from method §8.2's arm.
std::shared_ptr<const PlantModel> LoadArmPlant(
    MjModelPtr model, const std::filesystem::path& path);

// P0's two tolerances (method §8.2).
inline constexpr double kArmInverseDynamicsTolerance = 1e-9;  // relative
inline constexpr double kArmEnergyBalanceTolerance = 1e-4;    // relative
inline constexpr int kArmInverseDynamicsStates = 1000;

}  // namespace rfpt
