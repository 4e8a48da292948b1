// The controller interface. It knows nothing of MuJoCo: an observation in, a
// force out.
#pragma once

#include <string_view>

#include "control/gains.h"
#include "plant/types.h"

namespace rfpt {

// What the controller sees at cycle n (SPEC §5).
struct Observation {
  long cycle = 0;          // n; t = n h
  double t = 0;            // [s]
  Vec2 q = Vec2::Zero();   // measured q_n [m]
  Vec2 qd = Vec2::Zero();  // measured q̇_n [m/s]
  Vec2 qdd_prev =
      Vec2::Zero();  // realised q̈_{n−1} [m/s²]; meaningless at n = 0
  Vec2 q_nominal = Vec2::Zero();    // qN(t_n)
  Vec2 qd_nominal = Vec2::Zero();   // q̇N(t_n)
  Vec2 qdd_nominal = Vec2::Zero();  // q̈N(t_n)
};

// What one cycle produced; the metrics and the trace read it.
struct CycleRecord {
  Vec2 e = Vec2::Zero();          // qN − q
  Vec2 ed = Vec2::Zero();         // q̇N − q̇
  Vec2 r_desired = Vec2::Zero();  // r_d = q̈N + K1 e + K2 ė
  Vec2 r =
      Vec2::Zero();  // the acceleration command actually used (RFPT-deformed)
  Vec2 force = Vec2::Zero();  // F_n
};

// Everything a controller needs at construction.
struct ControllerConfig {
  double timestep = 1e-4;  // h [s]: one control cycle per MuJoCo step
  ControllerGains gains;
  Theta theta0;  // the initial model Θ̂_0
};

class Controller {
 public:
  virtual ~Controller() = default;

  // The CLI name (SPEC §5's table).
  virtual std::string_view name() const = 0;
  // Back to the state before cycle 0.
  virtual void Reset() = 0;
  // Runs cycle n: advances the adaptive state exactly once and returns F_n.
  // Observations must come in order n = 0, 1, 2, … after Reset().
  virtual Vec2 Compute(const Observation& obs) = 0;
  // Θ̂_n, the estimate used in the last Compute (Θ̂_0 before the first).
  virtual const Theta& theta_hat() const = 0;
  // The last cycle's record.
  const CycleRecord& last() const { return last_; }

 protected:
  CycleRecord last_;
};

}  // namespace rfpt
