// What an episode hands out every `trace_every` cycles: cycle n as the
// controller saw and produced it, plus the realised q̈_n. The episode knows
// only this interface; io/trace.h writes it as CSV.
#pragma once

#include <span>

#include "control/controller.h"
#include "core/axes.h"
#include "sim/trajectory.h"

namespace rfpt {

struct CycleSample {
  double t;
  const AxisVector* q;  // the engine's true q_n, q̇_n
  const AxisVector* qd;
  const AxisVector* e;  // the true error qN(t_n) − q_n
  const AxisVector* qdd_realised;
  const CycleRecord* record;
  const AxisVector* disturbance;
  const Observation* observed;  // what the sensor model gave the controller,
                                // with the nominal state qN, q̇N, q̈N
  const AxisVector* applied;    // what the actuator model gave the engine
  std::span<const double> theta_hat;
};

class CycleSink {
 public:
  virtual ~CycleSink() = default;
  // Called from the episode's loop: must not allocate.
  virtual void Write(const CycleSample& sample) = 0;
};

}  // namespace rfpt
