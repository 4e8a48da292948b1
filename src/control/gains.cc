// Every gain a controller can have, declared once, and how a scenario's values
// resolve.
#include "control/gains.h"

#include <cmath>

#include "util/format.h"

namespace rfpt {
namespace {

constexpr double kInf = HUGE_VAL;

// method §5 (defaults) and §11 (tuning intervals).
constexpr std::array<GainSpec, kGainCount> kGains = {{
    {Gain::kLambda, "lambda", "1/s",
     "Λ of the kinematic rule: K1 = Λ², K2 = 2Λ (method §3)", 10.0, 0, true,
     kInf, true, 1, 100, true},
    {Gain::kRfptKc, "rfpt_Kc", "m/s²", "RFPT Kc (eq. 6)", -1e6, -kInf, false,
     kInf, true, -1e8, -1e3, true},
    {Gain::kRfptBc, "rfpt_Bc", "1", "RFPT Bc (eq. 6)", 1.0, -kInf, false, kInf,
     false, 0, 0, false},
    {Gain::kRfptAc, "rfpt_Ac", "s²/m", "RFPT Ac (eq. 6)", 1e-8, -kInf, false,
     kInf, true, 1e-10, 1e-6, true},
    {Gain::kMaidcrAlpha, "maidcr_alpha", "1/s",
     "modified AIDCR learning rate α (eq. 7)", 5.0, 0, false, kInf, true, 0.1,
     100, true},
    {Gain::kMaidcrEpsilon, "maidcr_epsilon", "1",
     "modified AIDCR ε: keeps the Gram-Schmidt divisions regular", 1e-6, 0,
     false, kInf, false, 0, 0, false},
    {Gain::kAidcrGamma, "aidcr_gamma", "1",
     "original AIDCR adaptation gain Γ = γ I", 1e6, 0, false, kInf, true, 1e2,
     1e8, true},
    {Gain::kSlKD, "sl_KD", "N s/m (N m s/rad on hinges)",
     "Slotine-Li feedback gain K_D", 100.0, 0, false, kInf, true, 1, 1e4, true},
    {Gain::kSlGamma, "sl_gamma", "1", "Slotine-Li adaptation gain Γ = γ I",
     300.0, 0, false, kInf, true, 1, 1e5, true},
}};

}  // namespace

std::span<const GainSpec> AllGains() { return kGains; }

const GainSpec& SpecOf(Gain g) { return kGains[static_cast<int>(g)]; }

const GainSpec* FindGain(std::string_view name) {
  for (const GainSpec& g : kGains) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

std::string GainProblem(const GainSpec& spec, double value) {
  if (!std::isfinite(value)) return "must be finite";
  if (spec.min_exclusive ? !(value > spec.min) : !(value >= spec.min)) {
    if (spec.min == 0) {
      return spec.min_exclusive ? "must be positive" : "must be non-negative";
    }
    return std::string("must be ") + (spec.min_exclusive ? "> " : "≥ ") +
           Short(spec.min);
  }
  if (value > spec.max) return "must be ≤ " + Short(spec.max);
  return "";
}

GainValues::GainValues() {
  for (const GainSpec& g : kGains)
    values_[static_cast<int>(g.id)] = g.default_value;
}

}  // namespace rfpt
