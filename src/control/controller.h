// The controller interface. It knows nothing of MuJoCo: an observation in, a
// force out (method §5).
//
// The contract that makes "the controller advances exactly once per mj_step"
// hold whoever drives it: Compute() derives cycle n's record (and force) from
// the state left by cycle n−1 and changes nothing that a later Compute() would
// read, so calling it again for the same cycle (RK4 stages, a renderer's
// mj_forward) gives the same force; Advance() then commits cycle n, once.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "control/gains.h"
#include "core/axes.h"

namespace rfpt {

// What the controller sees at cycle n. Every vector has the plant's N entries.
struct Observation {
  long cycle = 0;          // n; t = n h
  double t = 0;            // [s]
  AxisVector q;            // measured q_n
  AxisVector qd;           // measured q̇_n
  AxisVector qdd_prev;     // realised q̈_{n−1}; meaningless at n = 0
  AxisVector q_nominal;    // qN(t_n)
  AxisVector qd_nominal;   // q̇N(t_n)
  AxisVector qdd_nominal;  // q̈N(t_n)

  explicit Observation(int n = 0)
      : q(AxisVector::Zero(n)),
        qd(AxisVector::Zero(n)),
        qdd_prev(AxisVector::Zero(n)),
        q_nominal(AxisVector::Zero(n)),
        qd_nominal(AxisVector::Zero(n)),
        qdd_nominal(AxisVector::Zero(n)) {}
};

// What one cycle produced; the metrics and the trace read it.
struct CycleRecord {
  AxisVector e;          // qN − q
  AxisVector ed;         // q̇N − q̇
  AxisVector r_desired;  // r_d = q̈N + K1 e + K2 ė
  AxisVector r;          // the acceleration command used (RFPT-deformed)
  AxisVector force;      // F_n

  explicit CycleRecord(int n = 0)
      : e(AxisVector::Zero(n)),
        ed(AxisVector::Zero(n)),
        r_desired(AxisVector::Zero(n)),
        r(AxisVector::Zero(n)),
        force(AxisVector::Zero(n)) {}

  // The cycle's values, from any vectors of the record's axes (a controller's
  // fixed-size or run-time ones).
  template <class V>
  void Set(const V& e_n, const V& ed_n, const V& r_desired_n, const V& r_n,
           const V& force_n) {
    e = e_n;
    ed = ed_n;
    r_desired = r_desired_n;
    r = r_n;
    force = force_n;
  }
};

// Everything a controller needs at construction.
struct ControllerConfig {
  double timestep = 1e-4;  // h [s]: one control cycle per MuJoCo step
  GainValues gains;        // validated when the controller is built
  ParamVector theta0;      // the initial model Θ̂_0 (P entries)
};

class Controller {
 public:
  virtual ~Controller() = default;

  // The CLI name (method §5's table).
  virtual std::string_view name() const = 0;
  // Back to the state before cycle 0.
  virtual void Reset() = 0;
  // Cycle n from the state after cycle n−1: the record, with F_n in
  // record.force. Changes no state that a later Compute reads; observations
  // come in order n = 0, 1, 2, … after Reset(), one Advance() between them.
  virtual const CycleRecord& Compute(const Observation& obs) const = 0;
  // Commits the last Compute as cycle n (exactly once per cycle).
  virtual void Advance() = 0;
  // Θ̂ of the last committed cycle (Θ̂_0 before the first).
  virtual std::span<const double> theta_hat() const = 0;
  // The last Compute's record.
  virtual const CycleRecord& last() const = 0;
  // Why the last Compute failed, or empty (a plug-in's compute may refuse to
  // go on, method §12; a built-in never does). The run then stops. Not
  // virtual: the episode asks every cycle.
  std::string_view failure() const { return failure_; }

  // Compute then Advance: one whole cycle, for callers without an engine.
  const CycleRecord& Step(const Observation& obs) {
    const CycleRecord& rec = Compute(obs);
    Advance();
    return rec;
  }

 protected:
  // Set by a Compute that failed (mutable: Compute is const).
  mutable std::string failure_;
};

// A controller stopped the run (Controller::failure()): the controller, the
// cycle and its reason.
class ControllerFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rfpt
