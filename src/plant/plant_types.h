// The fixed-size types of a plant with N axes and P parameters, for the code
// that is compiled once per plant: its equations and the controllers.
#pragma once

#include <Eigen/Core>

namespace rfpt {

template <int N, int P>
struct PlantTypes {
  static constexpr int kAxes = N;
  static constexpr int kParams = P;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Theta = Eigen::Matrix<double, P, 1>;
  // Row-major: the tuners work on whole rows of Y, which are then contiguous.
  using Regressor = Eigen::Matrix<double, N, P, Eigen::RowMajor>;
  using Mat = Eigen::Matrix<double, N, N>;
};

}  // namespace rfpt
