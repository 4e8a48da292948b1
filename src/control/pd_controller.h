// `pd`: F = diag(m̂_0)(K1 e + K2 ė), no model terms and no adaptation (SPEC §5).
#pragma once

#include "control/controller.h"

namespace rfpt {

class PdController final : public Controller {
 public:
  explicit PdController(const ControllerConfig& config);

  std::string_view name() const override { return "pd"; }
  void Reset() override { last_ = CycleRecord{}; }
  Vec2 Compute(const Observation& obs) override;
  const Theta& theta_hat() const override { return config_.theta0; }

 private:
  ControllerConfig config_;
  Vec2 mass_;
};

}  // namespace rfpt
