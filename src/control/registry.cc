#include "control/registry.h"

#include <array>
#include <stdexcept>
#include <string>

#include "control/inverse_dynamics_controller.h"
#include "control/pd_controller.h"
#include "control/slotine_li.h"

namespace rfpt {
namespace {

template <AccelerationRule kRule, ParameterTuner kTuner>
std::unique_ptr<Controller> MakeInverseDynamics(const ControllerConfig& c,
                                                std::string_view name) {
  return std::make_unique<InverseDynamicsController>(std::string(name), kRule,
                                                     kTuner, c);
}

const std::array<ControllerInfo, 7> kControllers = {{
    {"pd", "PD with the initial masses, no model terms, no adaptation",
     [](const ControllerConfig& c) -> std::unique_ptr<Controller> {
       return std::make_unique<PdController>(c);
     }},
    {"ct", "computed torque with the fixed initial model",
     [](const ControllerConfig& c) {
       return MakeInverseDynamics<AccelerationRule::kKinematic,
                                  ParameterTuner::kNone>(c, "ct");
     }},
    {"aidcr",
     "adaptive inverse dynamics, original Lyapunov tuner (paper's baseline)",
     [](const ControllerConfig& c) {
       return MakeInverseDynamics<AccelerationRule::kKinematic,
                                  ParameterTuner::kOriginalAidcr>(c, "aidcr");
     }},
    {"maidcr",
     "modified AIDCR: Gram-Schmidt tuner, kinematic rule (paper Figs. 4-8)",
     [](const ControllerConfig& c) {
       return MakeInverseDynamics<AccelerationRule::kKinematic,
                                  ParameterTuner::kModifiedAidcr>(c, "maidcr");
     }},
    {"rfpt", "RFPT-deformed command with the fixed initial model",
     [](const ControllerConfig& c) {
       return MakeInverseDynamics<AccelerationRule::kRfpt,
                                  ParameterTuner::kNone>(c, "rfpt");
     }},
    {"rfpt-maidcr",
     "RFPT together with the modified AIDCR (the paper's symbiosis, Figs. 1-3, "
     "9-11)",
     [](const ControllerConfig& c) {
       return MakeInverseDynamics<AccelerationRule::kRfpt,
                                  ParameterTuner::kModifiedAidcr>(
           c, "rfpt-maidcr");
     }},
    {"slotine-li", "Slotine-Li adaptive control with sliding variable s",
     [](const ControllerConfig& c) -> std::unique_ptr<Controller> {
       return std::make_unique<SlotineLiController>(c);
     }},
}};

}  // namespace

std::span<const ControllerInfo> AllControllers() { return kControllers; }

const ControllerInfo* FindController(std::string_view name) {
  for (const ControllerInfo& info : kControllers) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

const ControllerInfo& ControllerNamed(std::string_view name) {
  if (const ControllerInfo* info = FindController(name)) return *info;
  std::string known;
  for (const ControllerInfo& c : kControllers) {
    known += (known.empty() ? "" : ", ") + std::string(c.name);
  }
  throw std::invalid_argument("unknown controller \"" + std::string(name) +
                              "\" (known: " + known + ")");
}

std::unique_ptr<Controller> MakeController(std::string_view name,
                                           const ControllerConfig& config) {
  return ControllerNamed(name).make(config);
}

}  // namespace rfpt
