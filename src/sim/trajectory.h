// Sums of sines: the nominal trajectory (method §3) and the disturbance forces
// (method §4).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/axes.h"

namespace rfpt {

// a·sin(ω t + φ) or a·cos(ω t + φ).
struct SineTerm {
  double amplitude = 0;
  double omega = 0;  // [rad/s]
  double phase = 0;  // [rad]
  bool cosine = false;
};

// Value and analytic derivatives of x(t) = Σ terms.
struct SineSum {
  std::vector<SineTerm> terms;

  void Eval(double t, double& x, double& xd, double& xdd) const {
    x = xd = xdd = 0;
    for (const SineTerm& s : terms) {
      const double arg = s.omega * t + s.phase;
      const double sn = std::sin(arg);
      const double cs = std::cos(arg);
      if (s.cosine) {
        x += s.amplitude * cs;
        xd -= s.amplitude * s.omega * sn;
        xdd -= s.amplitude * s.omega * s.omega * cs;
      } else {
        x += s.amplitude * sn;
        xd += s.amplitude * s.omega * cs;
        xdd -= s.amplitude * s.omega * s.omega * sn;
      }
    }
  }
  double Value(double t) const {
    double x, xd, xdd;
    Eval(t, x, xd, xdd);
    return x;
  }
};

struct NominalState {
  AxisVector q, qd, qdd;
};

// One sum of sines per axis (method §3; §8.1 for the chain).
struct NominalTrajectory {
  std::vector<SineSum> axis;

  NominalState At(double t) const {
    const int n = static_cast<int>(axis.size());
    NominalState s{AxisVector(n), AxisVector(n), AxisVector(n)};
    EvalInto(t, s);
    return s;
  }
  // The same into `s`, whose vectors already have one entry per axis (the
  // control cycle's path: no temporary to copy).
  void EvalInto(double t, NominalState& s) const {
    EvalInto(t, s.q, s.qd, s.qdd);
  }
  void EvalInto(double t, AxisVector& q, AxisVector& qd,
                AxisVector& qdd) const {
    for (int i = 0; i < static_cast<int>(axis.size()); ++i)
      axis[i].Eval(t, q(i), qd(i), qdd(i));
  }
};

// Fd(t) = w(t)·(Σ terms) inside [start, end), zero outside; w(t) = sin(π (t −
// start)/(end − start)) rises from and returns to zero so the disturbance
// switches on and off smoothly (method §4). One sum per axis.
struct Disturbance {
  bool enabled = false;
  double start = 4.0;  // [s]
  double end = 8.0;    // [s]
  std::vector<SineSum> force;

  bool Active(double t) const { return enabled && t >= start && t < end; }
  AxisVector At(double t) const {
    const int n = static_cast<int>(force.size());
    if (!Active(t)) return AxisVector::Zero(n);
    const double w = std::sin(std::numbers::pi * (t - start) / (end - start));
    AxisVector f(n);
    for (int i = 0; i < n; ++i) f(i) = w * force[i].Value(t);
    return f;
  }
};

}  // namespace rfpt
