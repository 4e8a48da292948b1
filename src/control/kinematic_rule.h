// The kinematic rule of SPEC §3: the desired acceleration that makes e decay.
#pragma once

#include "control/controller.h"

namespace rfpt {

// Fills e, ė and r_d = q̈N + K1 e + K2 ė of `rec` from `obs`.
inline void ApplyKinematicRule(const Observation& obs, const ControllerGains& g,
                               CycleRecord& rec) {
  rec.e = obs.q_nominal - obs.q;
  rec.ed = obs.qd_nominal - obs.qd;
  rec.r_desired = obs.qdd_nominal + g.K1() * rec.e + g.K2() * rec.ed;
}

}  // namespace rfpt
