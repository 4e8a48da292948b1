// The two-link arm of method §8.2 as pure math: no MuJoCo.
//
//   M(q) q̈ + C(q, q̇) q̇ + G(q) + B q̇ = τ + τd
//
// with Θ = [a1 … a7] (seven lumped parameters, all linear in Y):
//   a1 = I1 + m1 lc1² + I2 + m2 (l1² + lc2²),  a2 = m2 l1 lc2,
//   a3 = I2 + m2 lc2²,  a4 = g (m1 lc1 + m2 l1),  a5 = g m2 lc2,
//   a6 = b1,  a7 = b2.
// Angles are measured from +x towards +z (the hinge axes point along −y), so
// the potential energy is V(q) = a4 sin q1 + a5 sin(q1 + q2) and the gravity
// torque G = ∂V/∂q = [a4 cos q1 + a5 cos(q1 + q2), a5 cos(q1 + q2)].
#pragma once

#include <cmath>

#include "plant/plant_types.h"

namespace rfpt {

enum ArmColumn : int {
  kArmA1 = 0,  // I1 + m1 lc1² + I2 + m2 (l1² + lc2²)  [kg m²]
  kArmA2 = 1,  // m2 l1 lc2                           [kg m²]
  kArmA3 = 2,  // I2 + m2 lc2²                        [kg m²]
  kArmA4 = 3,  // g (m1 lc1 + m2 l1)                  [N m]
  kArmA5 = 4,  // g m2 lc2                            [N m]
  kArmA6 = 5,  // b1, the shoulder's viscous damping  [N m s/rad]
  kArmA7 = 6,  // b2, the elbow's                     [N m s/rad]
};
inline constexpr int kArmParams = 7;

struct ArmModel : PlantTypes<2, kArmParams> {
  // Y(q, q̇, v, a) of method §8.2: Y Θ = M a + C(q, q̇) v + G(q) + B v, with
  // C = [[−η q̇2, −η (q̇1 + q̇2)], [η q̇1, 0]] and η = a2 sin q2 (the factoring
  // for which Ṁ − 2C is skew-symmetric, as Slotine–Li needs).
  static Regressor Y(const Vec& q, const Vec& qd, const Vec& v, const Vec& a) {
    // cos(q1 + q2) from the angles' own sines and cosines: two sincos
    // instead of three trigonometric calls (the arm's controllers evaluate Y
    // twice a cycle).
    const double c2 = std::cos(q(1)), s2 = std::sin(q(1));
    const double g1 = std::cos(q(0)), s1 = std::sin(q(0));
    const double g12 = g1 * c2 - s1 * s2;
    Regressor y = Regressor::Zero();
    y(0, kArmA1) = a(0);
    y(0, kArmA2) =
        c2 * (2 * a(0) + a(1)) - s2 * (qd(1) * v(0) + (qd(0) + qd(1)) * v(1));
    y(0, kArmA3) = a(1);
    y(0, kArmA4) = g1;
    y(0, kArmA5) = g12;
    y(0, kArmA6) = v(0);
    y(1, kArmA2) = c2 * a(0) + s2 * qd(0) * v(0);
    y(1, kArmA3) = a(0) + a(1);
    y(1, kArmA5) = g12;
    y(1, kArmA7) = v(1);
    return y;
  }

  // ∂(Y Θ)/∂a in closed form:
  //   M = [[a1 + 2 a2 cos q2, a3 + a2 cos q2], [a3 + a2 cos q2, a3]].
  static Mat Inertia(const Vec& q, const Theta& theta) {
    const double c2 = std::cos(q(1));
    const double off = theta(kArmA3) + theta(kArmA2) * c2;
    Mat m;
    m << theta(kArmA1) + 2 * theta(kArmA2) * c2, off, off, theta(kArmA3);
    return m;
  }

  // V(q), zero at q = 0: the gravity part of the energy balance (P0).
  static double PotentialEnergy(const Vec& q, const Theta& theta) {
    return theta(kArmA4) * std::sin(q(0)) +
           theta(kArmA5) * std::sin(q(0) + q(1));
  }
};

}  // namespace rfpt
