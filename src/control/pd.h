// pd (method §5): F = M̂(q_n; Θ̂_0)(K1 e + K2 ė), no model terms, no
// adaptation. It has no acceleration command; r is reported as r_d.
#pragma once

#include "control/builtin_gains.h"
#include "control/controller_base.h"
#include "control/inertia.h"

namespace rfpt {

// pd keeps nothing but Θ̂_0.
template <class Model>
struct FixedModelState {
  typename Model::Theta theta_hat;
};

template <class Model>
class PdController final
    : public ControllerBase<Model, FixedModelState<Model>> {
  using Base = ControllerBase<Model, FixedModelState<Model>>;
  using typename Base::Vec;

 public:
  PdController(std::string_view name, const ControllerConfig& config)
      : Base(name, config) {}

  const CycleRecord& Compute(const Observation& obs) const override {
    Vec e, ed, r_desired;
    this->KinematicRule(obs, e, ed, r_desired);
    const Vec q(obs.q);
    const Vec force = ApplyInertia<Model::kAxes>(
        InertiaFromRegressor<Model>(q, this->initial_.theta_hat),
        this->k1_ * e + this->k2_ * ed);
    this->Record(e, ed, r_desired, r_desired, force);
    return this->last();
  }
};

namespace builtin {

struct PdDefinition {
  static constexpr std::string_view kName = "pd";
  static constexpr std::string_view kDescription =
      "PD with the initial model's inertia, no model terms, no adaptation";
  static std::vector<GainSpec> Gains() { return {builtin_gains::Lambda()}; }
  template <class Model>
  using For = PdController<Model>;
};

}  // namespace builtin
}  // namespace rfpt
