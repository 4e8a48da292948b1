// An integrator of eq. 1 for N oscillators written from the method's
// equations alone (no MuJoCo, no regressor, no passive hook): the oracle the
// MuJoCo plant is checked against (P0, method §7 and §8.1).
#pragma once

#include <vector>

namespace rfpt {

// One oscillator in method §1's columns.
struct Eq1Oscillator {
  double m, mu, c, k, beta, lambda;
};

struct Eq1State {
  std::vector<double> q, qd;
};

// q̈ of eq. 1: m_i q̈_i = F_i − μ_i(Σ q_j² − c_i) q̇_i − k_i q_i − β_i q_i³ − λ_i
// q_i⁵.
std::vector<double> Eq1Acceleration(const std::vector<Eq1Oscillator>& osc,
                                    const Eq1State& s,
                                    const std::vector<double>& force);

// One semi-implicit Euler step, as MuJoCo's Euler integrator with no joint
// damping: q̇ ← q̇ + h q̈,  q ← q + h q̇ (the updated velocity).
void Eq1EulerStep(const std::vector<Eq1Oscillator>& osc, double h,
                  const std::vector<double>& force, Eq1State& s);

}  // namespace rfpt
