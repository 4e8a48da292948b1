#include "sim/eq1_integrator.h"

#include <cmath>

namespace rfpt {

Vec2 Eq1Acceleration(const VdpParams& p, const Eq1State& s, const Vec2& force) {
  const double q1 = s.q(0);
  const double q2 = s.q(1);
  Vec2 acc;
  for (int i = 0; i < kDof; ++i) {
    const OscillatorParams& o = p.osc[i];
    const double qi = s.q(i);
    const double rest = o.mu * (q1 * q1 + q2 * q2 - o.c) * s.qd(i) + o.k * qi +
                        o.beta * std::pow(qi, 3) + o.lambda * std::pow(qi, 5);
    acc(i) = (force(i) - rest) / o.mass;
  }
  return acc;
}

void Eq1EulerStep(const VdpParams& p, double h, const Vec2& force,
                  Eq1State& s) {
  const Vec2 acc = Eq1Acceleration(p, s, force);
  s.qd += h * acc;
  s.q += h * s.qd;
}

}  // namespace rfpt
