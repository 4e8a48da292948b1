// The errors that mean bad input.
#include "sweep/input_errors.h"

#include <stdexcept>

#include "control/controller.h"
#include "io/atomic_file.h"
#include "io/scenario_file.h"
#include "plant/mujoco_util.h"
#include "sweep/store.h"

namespace rfpt {

bool IsBadInput(const std::exception& e) {
  return dynamic_cast<const ModelError*>(&e) != nullptr ||
         dynamic_cast<const ScenarioError*>(&e) != nullptr ||
         dynamic_cast<const OutputError*>(&e) != nullptr ||
         dynamic_cast<const StoreError*>(&e) != nullptr ||
         dynamic_cast<const ControllerFailure*>(&e) != nullptr ||
         dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
}

}  // namespace rfpt
