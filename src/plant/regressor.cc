#include "plant/regressor.h"

#include <algorithm>

namespace rfpt {

Regressor VdpRegressor(const Vec2& q, const Vec2& qd, const Vec2& a) {
  const double r2 = q(0) * q(0) + q(1) * q(1);
  Regressor y = Regressor::Zero();
  for (int i = 0; i < kDof; ++i) {
    const double qi = q(i);
    const double qi3 = qi * qi * qi;
    y(i, ThetaIndex(i, kMassCol)) = a(i);
    y(i, ThetaIndex(i, kMuCol)) = qd(i) * r2;
    y(i, ThetaIndex(i, kMuCCol)) = -qd(i);
    y(i, ThetaIndex(i, kKCol)) = qi;
    y(i, ThetaIndex(i, kBetaCol)) = qi3;
    y(i, ThetaIndex(i, kLambdaCol)) = qi3 * qi * qi;
  }
  return y;
}

Vec2 VdpNonInertialForce(const VdpParams& p, const Vec2& q, const Vec2& qd) {
  const double r2 = q(0) * q(0) + q(1) * q(1);
  Vec2 f;
  for (int i = 0; i < kDof; ++i) {
    const OscillatorParams& o = p.osc[i];
    const double qi = q(i);
    const double qi3 = qi * qi * qi;
    f(i) = o.mu * (r2 - o.c) * qd(i) + o.k * qi + o.beta * qi3 +
           o.lambda * qi3 * qi * qi;
  }
  return f;
}

Vec2 MassEstimate(const Theta& theta) {
  Vec2 m;
  for (int i = 0; i < kDof; ++i) {
    m(i) = std::max(theta(ThetaIndex(i, kMassCol)), kMinMassEstimate);
  }
  return m;
}

}  // namespace rfpt
