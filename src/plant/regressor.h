// The regressor of eq. 3 and the plant's non-inertial forces (pure math, no
// MuJoCo).
#pragma once

#include "plant/types.h"
#include "plant/vdp_params.h"

namespace rfpt {

// Y(q, q̇, a) of SPEC §2: row i is nonzero only in its own block,
//   [a_i, q̇_i (q1² + q2²), −q̇_i, q_i, q_i³, q_i⁵],
// so that F + Fd = Y(q, q̇, q̈) Θ (eq. 3).
Regressor VdpRegressor(const Vec2& q, const Vec2& qd, const Vec2& a);

// Every term of eq. 1 except m q̈:
//   μ_i (q1² + q2² − c_i) q̇_i + k_i q_i + β_i q_i³ + λ_i q_i⁵.
// The passive hook writes its negative into qfrc_passive.
Vec2 VdpNonInertialForce(const VdpParams& p, const Vec2& q, const Vec2& qd);

// m_i from Θ, clamped to ≥ 1e-6 kg for use as a divisor (SPEC §5).
inline constexpr double kMinMassEstimate = 1e-6;
Vec2 MassEstimate(const Theta& theta);

}  // namespace rfpt
