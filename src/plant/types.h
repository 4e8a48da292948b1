// Fixed-size linear-algebra types of the two-oscillator plant (SPEC §2).
#pragma once

#include <Eigen/Core>

namespace rfpt {

inline constexpr int kDof = 2;  // two oscillators, one slide joint each
inline constexpr int kParamsPerAxis = 6;
inline constexpr int kParams = kDof * kParamsPerAxis;  // |Θ| = 12

using Vec2 = Eigen::Matrix<double, kDof, 1>;
using Theta = Eigen::Matrix<double, kParams, 1>;
// Row-major: the tuners work on whole rows of Y, which are then contiguous.
using Regressor = Eigen::Matrix<double, kDof, kParams, Eigen::RowMajor>;

}  // namespace rfpt
