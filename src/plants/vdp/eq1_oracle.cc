// An independent integrator of eq. 1: the van der Pol plants' P0 oracle.
#include "plants/vdp/eq1_oracle.h"

#include <cmath>

namespace rfpt {

std::vector<double> Eq1Acceleration(const std::vector<Eq1Oscillator>& osc,
                                    const Eq1State& s,
                                    const std::vector<double>& force) {
  double radius_sq = 0;
  for (double q : s.q) radius_sq += std::pow(q, 2);
  std::vector<double> acc(osc.size());
  for (size_t i = 0; i < osc.size(); ++i) {
    const Eq1Oscillator& o = osc[i];
    const double q = s.q[i];
    const double rest = o.mu * (radius_sq - o.c) * s.qd[i] + o.k * q +
                        o.beta * std::pow(q, 3) + o.lambda * std::pow(q, 5);
    acc[i] = (force[i] - rest) / o.m;
  }
  return acc;
}

void Eq1EulerStep(const std::vector<Eq1Oscillator>& osc, double h,
                  const std::vector<double>& force, Eq1State& s) {
  const std::vector<double> acc = Eq1Acceleration(osc, s, force);
  for (size_t i = 0; i < osc.size(); ++i) {
    s.qd[i] += h * acc[i];
    s.q[i] += h * s.qd[i];
  }
}

}  // namespace rfpt
