// Run-time sized per-axis and per-parameter vectors with fixed capacity.
// Below every layer (Eigen only): the controllers (control/), the plants
// (plant/, plants/) and everything above them share these types, so no layer
// includes another just for them.
//
// The layers that serve every plant (episode loop, metrics, trace, renderer)
// work on these: their size is set once when a run is built and their storage
// is inline, so nothing on the per-cycle path touches the heap. Controllers
// and plant equations use fixed-size types of their own N and P.
#pragma once

#include <Eigen/Core>
#include <span>

namespace rfpt {

inline constexpr int kMaxAxes = 6;     // joints of the largest plant we build
inline constexpr int kMaxParams = 36;  // entries of the largest Θ

using AxisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes, 1>;
using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;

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
