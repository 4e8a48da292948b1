// Run-time sized per-axis and per-parameter vectors.
// Below every layer (Eigen only): the controllers (control/), the plants
// (plant/, plants/) and everything above them share these types, so no layer
// includes another just for them.
//
// The layers that serve every plant (episode loop, metrics, trace, renderer)
// work on per-axis vectors: their size is set once when a run is built and
// their storage is inline (up to kMaxAxes), so nothing on the per-cycle path
// touches the heap. Per-parameter vectors (Θ_true, Θ̂_0) are made when a run
// is built and never on the per-cycle path: they live on the heap, so P has
// no cap. The shipped plants' controllers and equations use fixed-size types
// of their own N and P; the generic plant's (method §13) are sized when the
// run is built (control/run_time_controllers.h).
#pragma once

#include <Eigen/Core>
#include <span>

namespace rfpt {

// Joints of the largest plant a run may have (the generic plant refuses a
// model with more); inline storage of 256 bytes per AxisVector.
inline constexpr int kMaxAxes = 32;

using AxisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes, 1>;
using ParamVector = Eigen::VectorXd;

// AxisValues(a, b, …): an AxisVector of the given entries.
template <class... T>
AxisVector AxisValues(T... values) {
  AxisVector v(static_cast<int>(sizeof...(T)));
  int i = 0;
  ((v(i++) = static_cast<double>(values)), ...);
  return v;
}

inline std::span<const double> AsSpan(const AxisVector& v) {
  return {v.data(), static_cast<size_t>(v.size())};
}
inline std::span<const double> AsSpan(const ParamVector& v) {
  return {v.data(), static_cast<size_t>(v.size())};
}

}  // namespace rfpt
