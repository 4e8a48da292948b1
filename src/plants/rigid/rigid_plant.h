// Method §13's generic rigid-body plant: any MJCF tree of hinge and slide
// joints without the rfpt_plant tag (or tagged "rigid"), its Y from the
// engine's kinematics (rigid_regressor.h), Θ_true from the compiled model,
// and its P0 against the engine (mj_inverse, mj_fullM, Ṁ − 2C skew, the
// engine's own energy in an open-loop run).
//
// The built-in controllers run on it at its N and P
// (control/run_time_controllers.h); a model without actuators takes the
// controller's force as a generalised force on each dof
// (PlantModel::generalised_forces()). A model with more than kMaxAxes joints
// (core/axes.h) is refused; P has no cap.
#pragma once

#include <filesystem>
#include <memory>

#include "plant/plant.h"

namespace rfpt {

// Builds the generic plant from a compiled model; throws ModelError naming
// `path`, the element and the attribute §13 refuses (one line).
std::shared_ptr<const PlantModel> LoadRigidPlant(
    MjModelPtr model, const std::filesystem::path& path);

// P0's tolerances (method §13; the energy balance as §8.2's).
inline constexpr double kRigidInverseDynamicsTolerance = 1e-9;  // relative
inline constexpr double kRigidInertiaTolerance = 1e-9;          // relative
inline constexpr double kRigidSkewTolerance = 1e-6;             // relative
inline constexpr double kRigidEnergyBalanceTolerance = 1e-4;    // relative
inline constexpr int kRigidCheckStates = 1000;

}  // namespace rfpt
