#include "control/inverse_dynamics_controller.h"

#include <utility>

#include "control/gram_schmidt_tuner.h"
#include "control/kinematic_rule.h"
#include "control/lyapunov_tuner.h"
#include "plant/regressor.h"

namespace rfpt {

InverseDynamicsController::InverseDynamicsController(
    std::string name, AccelerationRule rule, ParameterTuner tuner,
    const ControllerConfig& config)
    : name_(std::move(name)),
      rule_(rule),
      tuner_(tuner),
      config_(config),
      rfpt_(
          {config.gains.rfpt_Kc, config.gains.rfpt_Bc, config.gains.rfpt_Ac}) {
  const Eigen::Matrix2d p = LyapunovP(config.gains.K1(), config.gains.K2());
  p12_ = p(0, 1);
  p22_ = p(1, 1);
  Reset();
}

void InverseDynamicsController::Reset() {
  theta_hat_ = config_.theta0;
  rfpt_.Reset();
  has_previous_ = false;
  last_ = CycleRecord{};
}

void InverseDynamicsController::Tune(const Observation& obs) {
  const double h = config_.timestep;
  const Regressor y = VdpRegressor(q_prev_, qd_prev_, obs.qdd_prev);
  const Vec2 m_hat = MassEstimate(theta_hat_);
  switch (tuner_) {
    case ParameterTuner::kNone:
      break;
    case ParameterTuner::kModifiedAidcr: {  // eqs. 5 and 7
      const Vec2 b = m_hat.cwiseProduct(r_prev_ - obs.qdd_prev);
      GramSchmidtUpdate(y, b, h * config_.gains.maidcr_alpha,
                        config_.gains.maidcr_epsilon, theta_hat_);
      break;
    }
    case ParameterTuner::kOriginalAidcr:
      LyapunovUpdate(y, m_hat, e_prev_, ed_prev_, p12_, p22_,
                     h * config_.gains.aidcr_gamma, theta_hat_);
      break;
  }
}

Vec2 InverseDynamicsController::Compute(const Observation& obs) {
  // 1. e, ė, r_d.
  ApplyKinematicRule(obs, config_.gains, last_);
  // 2. The acceleration command.
  if (rule_ == AccelerationRule::kRfpt) {
    last_.r = has_previous_ ? rfpt_.Next(obs.qdd_prev, last_.r_desired)
                            : rfpt_.Start(last_.r_desired);
  } else {
    last_.r = last_.r_desired;
  }
  // 3. Tuning from cycle n−1 (Θ̂ unchanged at n = 0).
  if (has_previous_) Tune(obs);
  // 4. F_n = Y(q_n, q̇_n, r_n) Θ̂_n.
  last_.force = VdpRegressor(obs.q, obs.qd, last_.r) * theta_hat_;

  has_previous_ = true;
  q_prev_ = obs.q;
  qd_prev_ = obs.qd;
  e_prev_ = last_.e;
  ed_prev_ = last_.ed;
  r_prev_ = last_.r;
  return last_.force;
}

}  // namespace rfpt
