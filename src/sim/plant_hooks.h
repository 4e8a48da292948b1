// Hooks for stepping the bare plant: eq. 1's passive forces and no controller
// (P0, benches).
#pragma once

#include "plant/mujoco_plant.h"
#include "sim/hooks.h"

namespace rfpt {

class PassivePlantHooks final : public StepHooks {
 public:
  explicit PassivePlantHooks(const PlantModel& plant) : plant_(plant) {}
  void OnPassive(const mjModel*, mjData* d) override {
    ApplyVdpPassiveForce(plant_, d);
  }
  void OnControl(const mjModel*, mjData*) override {}

 private:
  const PlantModel& plant_;
};

}  // namespace rfpt
