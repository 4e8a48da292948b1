// Robust Fixed Point Transformation: the adaptive deformation of eq. 6 (MIMO
// form, method §5 step 2).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace rfpt {

struct RfptParams {
  double Kc = -1e6;
  double Bc = 1.0;
  double Ac = 1e-8;
};

// σ(x) = x / (1 + |x|): the sigmoid of eq. 6.
inline double RfptSigmoid(double x) { return x / (1.0 + std::abs(x)); }

// r_n from r_{n−1}, the realised q̈_{n−1} and r_d,n (n ≥ 1; r_0 = r_d,0):
//   h = q̈_{n−1} − r_d,n;  B = Bc σ(Ac ‖h‖);  r_n = (1 + B) r_{n−1} + B Kc
//   h/‖h‖.
// At the fixed point (q̈_{n−1} = r_d,n) the command is kept: r_n = r_{n−1}.
template <int N>
Eigen::Matrix<double, N, 1> RfptNext(
    const RfptParams& p, const Eigen::Matrix<double, N, 1>& r_prev,
    const Eigen::Matrix<double, N, 1>& qdd_prev,
    const Eigen::Matrix<double, N, 1>& r_desired) {
  const Eigen::Matrix<double, N, 1> h = qdd_prev - r_desired;
  const double norm = h.norm();
  if (norm == 0.0) return r_prev;
  const double B = p.Bc * RfptSigmoid(p.Ac * norm);
  return (1.0 + B) * r_prev + (B * p.Kc / norm) * h;
}

}  // namespace rfpt
