#include "plant/vdp_params.h"

namespace rfpt {

Theta VdpParams::theta() const {
  Theta t;
  for (int i = 0; i < kDof; ++i) {
    const OscillatorParams& p = osc[i];
    t(ThetaIndex(i, kMassCol)) = p.mass;
    t(ThetaIndex(i, kMuCol)) = p.mu;
    t(ThetaIndex(i, kMuCCol)) = p.mu * p.c;
    t(ThetaIndex(i, kKCol)) = p.k;
    t(ThetaIndex(i, kBetaCol)) = p.beta;
    t(ThetaIndex(i, kLambdaCol)) = p.lambda;
  }
  return t;
}

VdpParams VdpParams::FromTheta(const Theta& theta) {
  VdpParams p{};
  for (int i = 0; i < kDof; ++i) {
    OscillatorParams& o = p.osc[i];
    o.mass = theta(ThetaIndex(i, kMassCol));
    o.mu = theta(ThetaIndex(i, kMuCol));
    o.c = theta(ThetaIndex(i, kMuCCol)) / o.mu;
    o.k = theta(ThetaIndex(i, kKCol));
    o.beta = theta(ThetaIndex(i, kBetaCol));
    o.lambda = theta(ThetaIndex(i, kLambdaCol));
  }
  return p;
}

Theta TrueTheta() {
  Theta t;
  t << 10, 1, 3, 100, 1, 2, 15, 2, 6, 120, 2, 3;
  return t;
}

Theta InitialModelTheta() {
  Theta t;
  t << 5, 2, 7, 110, 0.9, 1.5, 5, 2, 7, 110, 3, 4;
  return t;
}

}  // namespace rfpt
