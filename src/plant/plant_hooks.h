// Hooks for stepping the bare plant: its passive forces and no controller
// (P0, benchmarks).
#pragma once

#include "plant/hooks.h"
#include "plant/plant.h"

namespace rfpt {

class PassiveOnlyHooks final : public StepHooks {
 public:
  explicit PassiveOnlyHooks(const PlantModel& plant) : plant_(plant) {}
  void OnPassive(const mjModel*, mjData* d) override {
    plant_.AddPassiveForce(d);
  }
  void OnControl(const mjModel*, mjData*) override {}

 private:
  const PlantModel& plant_;
};

}  // namespace rfpt
