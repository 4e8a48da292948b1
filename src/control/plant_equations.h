// What a controller may know of its plant (method §8 and §12's
// rfpt_plant_view): N, P, the names of the axes and parameters, the regressor
// Y(q, q̇, v, a) and the inertia M̂(q; Θ) = ∂(YΘ)/∂a, on plain arrays; and the
// built-in controllers instantiated for the plant's fixed-size equations.
// PlantModel (plant/plant.h) is one; the controllers need nothing else of it.
#pragma once

#include <memory>
#include <string_view>

namespace rfpt {

class Controller;
struct ControllerConfig;

class PlantEquations {
 public:
  virtual ~PlantEquations() = default;

  virtual int axis_count() const = 0;   // N
  virtual int param_count() const = 0;  // P
  virtual std::string_view axis_name(int i) const = 0;
  virtual std::string_view param_name(int j) const = 0;
  // Y(q, q̇, v, a), row-major N × P, into y.
  virtual void EvalRegressor(const double* q, const double* qd, const double* v,
                             const double* a, double* y) const = 0;
  // M̂(q; Θ), row-major N × N, into m; clamp: its eigenvalues clamped at
  // ≥ 1e-6 (control/inertia.h).
  virtual void EvalInertia(const double* q, const double* theta, bool clamp,
                           double* m) const = 0;
  // The built-in controller `name` (control/builtins.h) for these equations;
  // throws std::invalid_argument for a name that is not a built-in's.
  virtual std::unique_ptr<Controller> MakeBuiltin(
      std::string_view name, const ControllerConfig& config) const = 0;
};

}  // namespace rfpt
