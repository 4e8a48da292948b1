// What method §13's generic rigid-body plant refuses: every force the
// regressor's Θ cannot hold (joint limits, dry friction, springs, contacts,
// equality constraints, tendons, fluid forces) and every actuator other than
// one gear-1 motor per joint without control or force limits.
#pragma once

#include <mujoco/mujoco.h>

namespace rfpt {

// Throws std::invalid_argument with a one-line message naming the first
// element that is refused (`joint "elbow"`, `actuator "m1"`, …) and its
// attribute (`limited="true"`, `gear="2"`, …); returns for a model the
// generic plant takes.
void RefuseUnsupportedRigidModel(const mjModel* m);

}  // namespace rfpt
