// The table of method §9's robustness keys (the one list the parser allows and
// `rfptbench describe` prints).
#include "io/robustness_keys.h"

namespace rfpt {
namespace {

constexpr ScenarioKeyInfo kRobustnessKeys[] = {
    {"disturbance", "type", "",
     "enveloped, step, impulse, sine, white or ou (method §9)"},
    {"disturbance", "axes", "",
     "1-based axis numbers it acts on (default all)"},
    {"disturbance", "start", "s",
     "window start (optional; required: enveloped)"},
    {"disturbance", "end", "s", "window end, start < end ≤ duration"},
    {"disturbance.enveloped", "f1 … fN", "{F}",
     "sums of sines, times sin(π (t − start)/(end − start))"},
    {"disturbance.step", "f", "{F}", "constant force (per axis or one value)"},
    {"disturbance.impulse", "J", "{F} s", "impulse (per axis or one value)"},
    {"disturbance.impulse", "t0", "s", "pulse start"},
    {"disturbance.impulse", "width", "s", "pulse width ≥ h: f = J/width"},
    {"disturbance.sine", "a", "{F}", "amplitude of a sin(ω t + φ)"},
    {"disturbance.sine", "omega", "rad/s", "ω"},
    {"disturbance.sine", "phase", "rad", "φ (default 0)"},
    {"disturbance.white", "sigma", "{F}", "σ of the held Gaussian samples"},
    {"disturbance.white", "hold", "s",
     "a new sample every hold ≥ h (default h)"},
    {"disturbance.ou", "sigma", "{F}",
     "stationary σ of the Ornstein–Uhlenbeck force"},
    {"disturbance.ou", "tau", "s", "correlation time τ > 0"},
    {"sensor", "noise_q", "{q}",
     "σ of white noise on q (per axis or one value)"},
    {"sensor", "noise_qd", "{q}/s", "σ of white noise on q̇"},
    {"sensor", "quantum_q", "{q}", "q rounded to a multiple (0: off)"},
    {"sensor", "delay", "cycles",
     "the controller sees cycle n − k's measurement"},
    {"sensor", "qdd", "", "\"engine\" (realised q̈) or \"difference\" (of q̇ᵐ)"},
    {"sensor", "qdd_cutoff_hz", "Hz",
     "first-order low-pass of the difference (0: none)"},
    {"actuator", "lag", "s", "first-order lag τ_a (0: off)"},
    {"actuator", "rate_limit", "{F}/s",
     "|F_a,n − F_a,n−1| ≤ R h (per axis or one value; inf: off)"},
    {"actuator", "saturation", "{F}",
     "|F_a| ≤ F_max (per axis or one value; inf: off)"},
    {"plant", "scale", "",
     "factors > 0 on the true physical parameters: { k = 1.2 } on every axis, "
     "{ osc1 = { k = 1.2 } } on one (names: rfptbench describe)"},
    {"plant", "initial_model_error", "",
     "relative σ of Θ̂_0's error, drawn per replicate (0: off)"},
};

}  // namespace

std::vector<std::string> KeysOf(std::string_view section, int axes) {
  std::vector<std::string> keys;
  for (const ScenarioKeyInfo& k : kRobustnessKeys) {
    if (k.section != section) continue;
    if (k.key == "f1 … fN") {
      for (int i = 0; i < axes; ++i)
        keys.push_back("f" + std::to_string(i + 1));
    } else {
      keys.emplace_back(k.key);
    }
  }
  return keys;
}

std::span<const ScenarioKeyInfo> RobustnessKeys() { return kRobustnessKeys; }

std::string UnitFor(std::string_view unit, const AxisInfo& axis) {
  std::string out;
  for (size_t i = 0; i < unit.size();) {
    if (unit.substr(i, 3) == "{q}") {
      out += axis.unit;
      i += 3;
    } else if (unit.substr(i, 3) == "{F}") {
      out += axis.force_unit;
      i += 3;
    } else {
      out += unit[i++];
    }
  }
  return out;
}

}  // namespace rfpt
