#include "control/slotine_li.h"

#include "control/kinematic_rule.h"
#include "plant/regressor.h"

namespace rfpt {

SlotineLiController::SlotineLiController(const ControllerConfig& config)
    : config_(config) {
  Reset();
}

void SlotineLiController::Reset() {
  theta_hat_ = config_.theta0;
  has_previous_ = false;
  last_ = CycleRecord{};
}

Vec2 SlotineLiController::Compute(const Observation& obs) {
  const ControllerGains& g = config_.gains;
  ApplyKinematicRule(obs, g, last_);
  last_.r = last_.r_desired;  // Slotine–Li has no acceleration command;
                              // reported as r_d

  const Vec2 qd_ref = obs.qd_nominal + g.lambda * last_.e;
  const Vec2 qdd_ref = obs.qdd_nominal + g.lambda * last_.ed;
  const Vec2 s = obs.qd - qd_ref;
  const Regressor yr = VdpRegressor(obs.q, qd_ref, qdd_ref);
  if (has_previous_) {
    theta_hat_.noalias() -=
        (config_.timestep * g.sl_gamma) * (yr_prev_.transpose() * s_prev_);
  }
  last_.force = yr * theta_hat_ - g.sl_KD * s;

  has_previous_ = true;
  yr_prev_ = yr;
  s_prev_ = s;
  return last_.force;
}

}  // namespace rfpt
