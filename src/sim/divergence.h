// Method §9's divergence rule, for every run: the run stops at the first cycle
// whose commanded force, position or velocity is non-finite or beyond 1e10 in
// magnitude (MuJoCo's mjMAXVAL: it silently zeroes a larger control and resets
// the state on a larger position or velocity), and reports that cycle's t.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>

#include "core/axes.h"

namespace rfpt {

class DivergenceMonitor {
 public:
  static constexpr double kLimit = mjMAXVAL;

  // Each check returns false (and keeps t and the reason) when it finds the
  // run diverged; after the first failure the verdict no longer changes.
  bool CheckForce(double t, const AxisVector& force) {
    return Check(Bounded(force), t, "non-finite or huge control force");
  }
  // `engine_flagged`: MuJoCo met a bad number in this step (and reset the
  // state). `qdd` is the step's realised acceleration, fed to the next cycle.
  bool CheckState(double t, const AxisVector& q, const AxisVector& qd,
                  const AxisVector& qdd, bool engine_flagged) {
    return Check(
        !engine_flagged && Bounded(q) && Bounded(qd) && qdd.allFinite(), t,
        "non-finite or huge state");
  }

  bool diverged() const { return diverged_; }
  double at() const { return at_; }  // [s]
  const char* reason() const { return reason_; }
  void Reset() { *this = DivergenceMonitor(); }

 private:
  // |v_i| ≤ kLimit for every i; a NaN fails the comparison too.
  static bool Bounded(const AxisVector& v) {
    for (int i = 0; i < v.size(); ++i) {
      if (!(std::abs(v(i)) <= kLimit)) return false;
    }
    return true;
  }
  bool Check(bool ok, double t, const char* reason) {
    if (!ok && !diverged_) {
      diverged_ = true;
      at_ = t;
      reason_ = reason;
    }
    return !diverged_;
  }

  bool diverged_ = false;
  double at_ = 0;
  const char* reason_ = "";
};

}  // namespace rfpt
