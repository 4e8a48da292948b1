// The gains the built-in controllers declare (method §5 defaults, §11 tuning
// intervals). A gain two controllers share (lambda, the RFPT and modified
// AIDCR gains) is one spec here, so `[gains] lambda = …` means one thing.
#pragma once

#include <cmath>

#include "control/gains.h"

namespace rfpt::builtin_gains {

inline GainSpec Lambda() {
  return {
      "lambda", "1/s", "Λ of the kinematic rule: K1 = Λ², K2 = 2Λ (method §3)",
      10.0,     0,     true,
      HUGE_VAL, true,  1,
      100,      true};
}
inline GainSpec RfptKc() {
  return {"rfpt_Kc", "m/s²",    "RFPT Kc (eq. 6)",
          -1e6,      -HUGE_VAL, false,
          HUGE_VAL,  true,      -1e8,
          -1e3,      true};
}
inline GainSpec RfptBc() {
  return {"rfpt_Bc", "1",       "RFPT Bc (eq. 6)",
          1.0,       -HUGE_VAL, false,
          HUGE_VAL,  false,     0,
          0,         false};
}
inline GainSpec RfptAc() {
  return {"rfpt_Ac", "s²/m",    "RFPT Ac (eq. 6)",
          1e-8,      -HUGE_VAL, false,
          HUGE_VAL,  true,      1e-10,
          1e-6,      true};
}
inline GainSpec MaidcrAlpha() {
  return {"maidcr_alpha",
          "1/s",
          "modified AIDCR learning rate α (eq. 7)",
          5.0,
          0,
          false,
          HUGE_VAL,
          true,
          0.1,
          100,
          true};
}
inline GainSpec MaidcrEpsilon() {
  return {"maidcr_epsilon",
          "1",
          "modified AIDCR ε: keeps the Gram-Schmidt divisions regular",
          1e-6,
          0,
          false,
          HUGE_VAL,
          false,
          0,
          0,
          false};
}
inline GainSpec AidcrGamma() {
  return {"aidcr_gamma", "1",  "original AIDCR adaptation gain Γ = γ I",
          1e6,           0,    false,
          HUGE_VAL,      true, 1e2,
          1e8,           true};
}
inline GainSpec SlKD() {
  return {"sl_KD",
          "N s/m (N m s/rad on hinges)",
          "Slotine-Li feedback gain K_D",
          100.0,
          0,
          false,
          HUGE_VAL,
          true,
          1,
          1e4,
          true};
}
inline GainSpec SlGamma() {
  return {"sl_gamma", "1",  "Slotine-Li adaptation gain Γ = γ I",
          300.0,      0,    false,
          HUGE_VAL,   true, 1,
          1e5,        true};
}

}  // namespace rfpt::builtin_gains
