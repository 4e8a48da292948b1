// PlantEquations' array interface (control/plant_equations.h) over a plant's
// fixed-size equations `Model`: what a typed plant's EvalRegressor and
// EvalInertia forward to.
#pragma once

#include <Eigen/Core>

#include "control/inertia.h"

namespace rfpt {

template <class Model>
void EvalRegressorOf(const double* q, const double* qd, const double* v,
                     const double* a, double* y) {
  using Vec = typename Model::Vec;
  using RowMajor =
      Eigen::Matrix<double, Model::kAxes, Model::kParams,
                    Model::kParams == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  Eigen::Map<RowMajor> out(y);
  out = Model::Y(Vec(Eigen::Map<const Vec>(q)), Vec(Eigen::Map<const Vec>(qd)),
                 Vec(Eigen::Map<const Vec>(v)), Vec(Eigen::Map<const Vec>(a)));
}

template <class Model>
void EvalInertiaOf(const double* q, const double* theta, bool clamp,
                   double* m) {
  using Vec = typename Model::Vec;
  using Mat = typename Model::Mat;
  using RowMajor =
      Eigen::Matrix<double, Model::kAxes, Model::kAxes,
                    Model::kAxes == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  const Mat raw = InertiaFromRegressor<Model>(
      Vec(Eigen::Map<const Vec>(q)),
      typename Model::Theta(Eigen::Map<const typename Model::Theta>(theta)));
  Eigen::Map<RowMajor> out(m);
  if (clamp) {
    out = ClampedInertia<Model::kAxes>(raw).matrix();
  } else {
    out = raw;
  }
}

}  // namespace rfpt
