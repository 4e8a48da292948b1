// The five inverse-dynamics controllers (ct, aidcr, maidcr, rfpt, rfpt-maidcr):
// one class composed of an acceleration rule and a parameter tuner, F_n =
// Y(q_n, q̇_n, r_n) Θ̂_n.
#pragma once

#include <string>

#include "control/controller.h"
#include "control/rfpt.h"

namespace rfpt {

enum class AccelerationRule { kKinematic, kRfpt };
enum class ParameterTuner { kNone, kModifiedAidcr, kOriginalAidcr };

class InverseDynamicsController final : public Controller {
 public:
  InverseDynamicsController(std::string name, AccelerationRule rule,
                            ParameterTuner tuner,
                            const ControllerConfig& config);

  std::string_view name() const override { return name_; }
  void Reset() override;
  Vec2 Compute(const Observation& obs) override;
  const Theta& theta_hat() const override { return theta_hat_; }

 private:
  // Step 3 of SPEC §5's cycle: Θ̂_{n−1} → Θ̂_n from cycle n−1's record.
  void Tune(const Observation& obs);

  std::string name_;
  AccelerationRule rule_;
  ParameterTuner tuner_;
  ControllerConfig config_;
  RfptDeformation<kDof> rfpt_;
  double p12_;
  double p22_;

  Theta theta_hat_;
  bool has_previous_ = false;
  // Cycle n−1's record.
  Vec2 q_prev_ = Vec2::Zero();
  Vec2 qd_prev_ = Vec2::Zero();
  Vec2 e_prev_ = Vec2::Zero();
  Vec2 ed_prev_ = Vec2::Zero();
  Vec2 r_prev_ = Vec2::Zero();
};

}  // namespace rfpt
