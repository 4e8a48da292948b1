// slotine-li (method §5):
//   q̇r = q̇N + Λe,  q̈r = q̈N + Λė,  s = q̇ − q̇r,  Yr = Y(q, q̇, q̇r, q̈r)
//   Θ̂_n = Θ̂_{n−1} − h Γ Yr_{n−1}ᵀ s_{n−1}   (n ≥ 1)
//   F_n = Yr_n Θ̂_n − K_D s_n
// It has no acceleration command; r is reported as r_d.
#pragma once

#include "control/builtin_gains.h"
#include "control/controller_base.h"

namespace rfpt {

// What Slotine–Li keeps: Yr_{n−1} and s_{n−1}.
template <class Model>
struct SlotineLiState {
  typename Model::Theta theta_hat;
  bool has_previous = false;
  typename Model::Regressor yr = Model::Regressor::Zero();
  typename Model::Vec s = Model::Vec::Zero();
};

template <class Model>
class SlotineLiController final
    : public ControllerBase<Model, SlotineLiState<Model>> {
  using Base = ControllerBase<Model, SlotineLiState<Model>>;
  using typename Base::Regressor;
  using typename Base::Vec;

 public:
  SlotineLiController(std::string_view name, const ControllerConfig& config)
      : Base(name, config),
        kd_(this->gains_["sl_KD"]),
        gamma_(this->gains_["sl_gamma"]) {}

  const CycleRecord& Compute(const Observation& obs) const override {
    const auto& prev = this->state();
    auto& next = this->Stage();
    Vec e, ed, r_desired;
    this->KinematicRule(obs, e, ed, r_desired);
    const double lambda = this->lambda_;
    const Vec qd(obs.qd);
    const Vec qd_ref = Vec(obs.qd_nominal) + lambda * e;
    const Vec qdd_ref = Vec(obs.qdd_nominal) + lambda * ed;
    const Vec s = qd - qd_ref;
    const Regressor yr = Model::Y(Vec(obs.q), qd, qd_ref, qdd_ref);
    if (prev.has_previous) {
      next.theta_hat.noalias() -=
          (this->h_ * gamma_) * (prev.yr.transpose() * prev.s);
    }
    const Vec force = yr * next.theta_hat - kd_ * s;
    next.has_previous = true;
    next.yr = yr;
    next.s = s;
    this->Record(e, ed, r_desired, r_desired, force);
    return this->last();
  }

 private:
  double kd_, gamma_;
};

namespace builtin {

struct SlotineLiDefinition {
  static constexpr std::string_view kName = "slotine-li";
  static constexpr std::string_view kDescription =
      "Slotine-Li adaptive control with sliding variable s";
  static std::vector<GainSpec> Gains() {
    return {builtin_gains::Lambda(), builtin_gains::SlKD(),
            builtin_gains::SlGamma()};
  }
  template <class Model>
  using For = SlotineLiController<Model>;
};

}  // namespace builtin
}  // namespace rfpt
