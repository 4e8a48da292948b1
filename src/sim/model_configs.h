// What a scenario asks of the robustness models of method §9 (read from its
// [[disturbance]], [sensor] and [actuator] tables; sim/signal_models.h builds
// the models). Per-axis values have the plant's N entries.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/axes.h"
#include "sim/trajectory.h"

namespace rfpt {

// One [[disturbance]] term; it acts on the axes whose `on` entry is true.
struct DisturbanceTermSpec {
  enum class Type { kEnveloped, kStep, kImpulse, kSine, kWhite, kOu };
  Type type = Type::kStep;
  std::string name;  // "disturbance[k]": names its random stream
  std::vector<bool> on;
  bool windowed = false;  // active only for start ≤ t < end (not enveloped)
  double start = 0, end = 0;
  Disturbance enveloped;  // enveloped: method §4's form, its own window
  AxisVector value;  // step f [N], impulse J [N s], sine a [N], white and ou σ
  AxisVector omega, phase;   // sine [rad/s], [rad]
  double t0 = 0, width = 0;  // impulse: f = J/width on [t0, t0 + width)
  double hold = 0;           // white: a new sample every `hold` seconds
  double tau = 0;            // ou: correlation time [s]
};

struct SensorConfig {
  bool present = false;  // a [sensor] table was given (even with zero sizes)
  AxisVector noise_q, noise_qd;  // σ of the added white noise [m], [m/s]
  AxisVector quantum_q;          // q rounded to a multiple of it (0: off)
  int delay = 0;                 // k whole cycles
  bool qdd_difference = false;   // false: the engine's realised q̈
  double qdd_cutoff_hz = 0;      // low-pass of the difference (0: none)
};

struct ActuatorConfig {
  bool present = false;   // an [actuator] table was given
  double lag = 0;         // τ_a [s] (0: off)
  AxisVector rate_limit;  // R [N/s] per axis (∞: off)
  AxisVector saturation;  // F_max [N] per axis (∞: off)
};

}  // namespace rfpt
