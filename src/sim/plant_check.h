// P0 of SPEC §7: the MuJoCo plant against an independent integration of eq. 1.
#pragma once

#include "plant/mujoco_plant.h"

namespace rfpt {

struct PlantCheckResult {
  double max_abs_dq = 0;  // max over steps and axes of |q_mujoco − q_eq1| [m]
  double at_time = 0;     // simulated time of that maximum [s]
  long steps = 0;
  bool finite = true;
};

// Drives both with F1 = 50 sin 2t, F2 = −30 cos 3t from rest at q = (0.5, −0.3)
// for `duration` seconds. The oracle uses SPEC §1's table, not the model's
// numerics, so the check covers the model file as well as the passive hook.
PlantCheckResult RunPlantCheck(const PlantModel& plant, double duration = 20.0);

inline constexpr double kPlantCheckTolerance = 1e-9;  // [m], SPEC §7 P0

}  // namespace rfpt
