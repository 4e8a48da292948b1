// The named controllers of method §5: one list, looked up by name.
#include "control/registry.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace rfpt {
namespace {

using G = Gain;
constexpr std::array kPdGains = {G::kLambda};
constexpr std::array kAidcrGains = {G::kLambda, G::kAidcrGamma};
constexpr std::array kMaidcrGains = {G::kLambda, G::kMaidcrAlpha,
                                     G::kMaidcrEpsilon};
constexpr std::array kRfptGains = {G::kLambda, G::kRfptKc, G::kRfptBc,
                                   G::kRfptAc};
constexpr std::array kRfptMaidcrGains = {G::kLambda,      G::kRfptKc,
                                         G::kRfptBc,      G::kRfptAc,
                                         G::kMaidcrAlpha, G::kMaidcrEpsilon};
constexpr std::array kSlotineLiGains = {G::kLambda, G::kSlKD, G::kSlGamma};

const std::array<ControllerInfo, 7> kControllers = {{
    {ControllerKind::kPd, "pd",
     "PD with the initial model's inertia, no model terms, no adaptation",
     kPdGains},
    {ControllerKind::kCt, "ct", "computed torque with the fixed initial model",
     kPdGains},
    {ControllerKind::kAidcr, "aidcr",
     "adaptive inverse dynamics, original Lyapunov tuner (paper's baseline)",
     kAidcrGains},
    {ControllerKind::kMaidcr, "maidcr",
     "modified AIDCR: Gram-Schmidt tuner, kinematic rule (paper Figs. 4-8)",
     kMaidcrGains},
    {ControllerKind::kRfpt, "rfpt",
     "RFPT-deformed command with the fixed initial model", kRfptGains},
    {ControllerKind::kRfptMaidcr, "rfpt-maidcr",
     "RFPT together with the modified AIDCR (the paper's symbiosis, Figs. "
     "1-3, 9-11)",
     kRfptMaidcrGains},
    {ControllerKind::kSlotineLi, "slotine-li",
     "Slotine-Li adaptive control with sliding variable s", kSlotineLiGains},
}};

}  // namespace

bool ControllerInfo::Has(Gain g) const {
  return std::find(gains.begin(), gains.end(), g) != gains.end();
}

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

void CheckGains(const ControllerInfo& controller, const GainValues& gains) {
  for (Gain g : controller.gains) {
    const GainSpec& spec = SpecOf(g);
    const std::string problem = GainProblem(spec, gains[g]);
    if (!problem.empty()) {
      throw std::invalid_argument(std::string(controller.name) + ": gain " +
                                  std::string(spec.name) + " " + problem);
    }
  }
}

GainValues ResolveGains(const ControllerInfo& controller,
                        const GainOverrides& common, const GainOverrides& own) {
  GainValues values;
  for (const auto& [name, value] : common) {
    const GainSpec* spec = FindGain(name);
    if (spec == nullptr) {
      throw std::invalid_argument("unknown gain \"" + name + "\"");
    }
    if (controller.Has(spec->id)) values.Set(spec->id, value);
  }
  for (const auto& [name, value] : own) {
    const GainSpec* spec = FindGain(name);
    if (spec == nullptr || !controller.Has(spec->id)) {
      throw std::invalid_argument(std::string(controller.name) +
                                  " has no gain \"" + name + "\"");
    }
    values.Set(spec->id, value);
  }
  CheckGains(controller, values);
  return values;
}

}  // namespace rfpt
