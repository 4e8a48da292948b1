// `slotine-li`: the Slotine–Li adaptive law and tuner (SPEC §5).
//   q̇r = q̇N + Λe,  q̈r = q̈N + Λė,  s = q̇ − q̇r,  Yr = Y(q, q̇r, q̈r)
//   Θ̂_n = Θ̂_{n−1} − h Γ Yr_{n−1}ᵀ s_{n−1}   (n ≥ 1)
//   F_n = Yr_n Θ̂_n − K_D s_n
#pragma once

#include "control/controller.h"

namespace rfpt {

class SlotineLiController final : public Controller {
 public:
  explicit SlotineLiController(const ControllerConfig& config);

  std::string_view name() const override { return "slotine-li"; }
  void Reset() override;
  Vec2 Compute(const Observation& obs) override;
  const Theta& theta_hat() const override { return theta_hat_; }

  // The sliding variable s_n of the last cycle (for the Lyapunov-function
  // test).
  const Vec2& sliding() const { return s_prev_; }

 private:
  ControllerConfig config_;
  Theta theta_hat_;
  bool has_previous_ = false;
  Regressor yr_prev_ = Regressor::Zero();
  Vec2 s_prev_ = Vec2::Zero();
};

}  // namespace rfpt
