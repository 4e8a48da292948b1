#include "sim/signal_models.h"

namespace rfpt {

std::unique_ptr<DisturbanceModel> MakeDisturbanceModel(const Scenario&) {
  return nullptr;
}

std::unique_ptr<SensorModel> MakeSensorModel(const Scenario&) {
  return nullptr;
}

std::unique_ptr<ActuatorModel> MakeActuatorModel(const Scenario&) {
  return nullptr;
}

}  // namespace rfpt
