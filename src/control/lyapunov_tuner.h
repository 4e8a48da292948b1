// The original AIDCR tuner (Lyapunov, Craig–Hsu–Sastry form), method §5.
#pragma once

#include <Eigen/Core>

namespace rfpt {

// P solving AᵀP + PA = −I for the error dynamics A = [[0, 1], [−K1, −K2]]:
//   p12 = 1/(2 K1),  p22 = (1 + 1/K1)/(2 K2),  p11 = K2 p12 + K1 p22.
inline Eigen::Matrix2d LyapunovP(double K1, double K2) {
  const double p12 = 1.0 / (2.0 * K1);
  const double p22 = (1.0 + 1.0 / K1) / (2.0 * K2);
  const double p11 = K2 * p12 + K1 * p22;
  Eigen::Matrix2d p;
  p << p11, p12, p12, p22;
  return p;
}

// s_i = p12 e_i + p22 ė_i, per axis.
template <int N>
Eigen::Matrix<double, N, 1> LyapunovSliding(
    const Eigen::Matrix<double, N, 1>& e, const Eigen::Matrix<double, N, 1>& ed,
    double p12, double p22) {
  return p12 * e + p22 * ed;
}

// Θ̂ ← Θ̂ + h γ Φᵀ s with Φ = M̂⁻¹ Y (method §5 and §8), given
// inertia_solve_s = M̂⁻¹ s (M̂ symmetric, so Φᵀ s = Yᵀ M̂⁻¹ s).
template <int N, int P, int Layout>
void LyapunovUpdate(const Eigen::Matrix<double, N, P, Layout>& y,
                    const Eigen::Matrix<double, N, 1>& inertia_solve_s,
                    double h_gamma, Eigen::Matrix<double, P, 1>& theta_hat) {
  theta_hat.noalias() += h_gamma * (y.transpose() * inertia_solve_s);
}

}  // namespace rfpt
