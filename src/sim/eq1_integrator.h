// An integrator of eq. 1 written from the paper alone (no MuJoCo, no
// regressor): the oracle that the MuJoCo plant is checked against (SPEC §7,
// P0).
#pragma once

#include "plant/types.h"
#include "plant/vdp_params.h"

namespace rfpt {

struct Eq1State {
  Vec2 q = Vec2::Zero();
  Vec2 qd = Vec2::Zero();
};

// q̈ of eq. 1: m_i q̈_i = F_i − μ_i(q1² + q2² − c_i) q̇_i − k_i q_i − β_i q_i³ −
// λ_i q_i⁵.
Vec2 Eq1Acceleration(const VdpParams& p, const Eq1State& s, const Vec2& force);

// One semi-implicit Euler step, as MuJoCo's Euler integrator with no joint
// damping: q̇ ← q̇ + h q̈,  q ← q + h q̇ (the updated velocity).
void Eq1EulerStep(const VdpParams& p, double h, const Vec2& force, Eq1State& s);

}  // namespace rfpt
