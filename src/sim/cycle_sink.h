// What an episode hands out every `trace_every` cycles: cycle n as the
// controller saw and produced it, plus the realised q̈_n. The episode knows
// only this interface; io/trace.h writes it as CSV.
#pragma once

#include <span>

#include "control/controller.h"
#include "plant/axes.h"
#include "sim/trajectory.h"

namespace rfpt {

struct CycleSample {
  double t;
  const NominalState* nominal;
  const AxisVector* q;
  const AxisVector* qd;
  const AxisVector* qdd_realised;
  const CycleRecord* record;
  const AxisVector* disturbance;
  std::span<const double> theta_hat;
};

class CycleSink {
 public:
  virtual ~CycleSink() = default;
  // Called from the episode's loop: must not allocate.
  virtual void Write(const CycleSample& sample) = 0;
};

}  // namespace rfpt
