// Robust Fixed Point Transformation: the adaptive deformation of eq. 6 (MIMO
// form).
#pragma once

#include <cmath>

#include "plant/types.h"

namespace rfpt {

struct RfptParams {
  double Kc = -1e6;
  double Bc = 1.0;
  double Ac = 1e-8;
};

// σ(x) = x / (1 + |x|): the sigmoid of eq. 6.
inline double RfptSigmoid(double x) { return x / (1.0 + std::abs(x)); }

// Holds r_{n−1} and maps (q̈_{n−1}, r_d,n) to r_n:
//   h = q̈_{n−1} − r_d,n;  B = Bc σ(Ac ‖h‖);  r_n = (1 + B) r_{n−1} + B Kc
//   h/‖h‖.
// At its fixed point (q̈_{n−1} = r_d,n) the command is kept: r_n = r_{n−1}.
template <int N>
class RfptDeformation {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  explicit RfptDeformation(const RfptParams& p) : p_(p) {}

  void Reset() { started_ = false; }

  // First cycle: there is no realised response yet, so r_0 = r_d,0.
  const Vec& Start(const Vec& r_desired) {
    r_ = r_desired;
    started_ = true;
    return r_;
  }

  const Vec& Next(const Vec& qdd_realised_prev, const Vec& r_desired) {
    const Vec h = qdd_realised_prev - r_desired;
    const double norm = h.norm();
    if (norm != 0.0) {
      const double B = p_.Bc * RfptSigmoid(p_.Ac * norm);
      r_ = (1.0 + B) * r_ + (B * p_.Kc / norm) * h;
    }
    return r_;
  }

  bool started() const { return started_; }
  const Vec& command() const { return r_; }

 private:
  RfptParams p_;
  Vec r_ = Vec::Zero();
  bool started_ = false;
};

}  // namespace rfpt
