#include "control/pd_controller.h"

#include "control/kinematic_rule.h"
#include "plant/regressor.h"

namespace rfpt {

PdController::PdController(const ControllerConfig& config)
    : config_(config), mass_(MassEstimate(config.theta0)) {}

Vec2 PdController::Compute(const Observation& obs) {
  ApplyKinematicRule(obs, config_.gains, last_);
  last_.r =
      last_.r_desired;  // no acceleration command to deform; reported as r_d
  last_.force = mass_.cwiseProduct(config_.gains.K1() * last_.e +
                                   config_.gains.K2() * last_.ed);
  return last_.force;
}

}  // namespace rfpt
