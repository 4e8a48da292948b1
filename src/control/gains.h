// Every gain of SPEC §5, with the SPEC default. A scenario may override any of
// them.
#pragma once

namespace rfpt {

struct ControllerGains {
  double lambda =
      10.0;  // Λ [1/s] of the kinematic rule; K1 = Λ², K2 = 2Λ (SPEC §3)
  double rfpt_Kc = -1e6;      // RFPT Kc (eq. 6)
  double rfpt_Bc = 1.0;       // RFPT Bc
  double rfpt_Ac = 1e-8;      // RFPT Ac
  double maidcr_alpha = 5.0;  // modified AIDCR α [1/s] (eq. 7)
  double maidcr_epsilon =
      1e-6;                  // modified AIDCR ε, keeps the divisions regular
  double aidcr_gamma = 1e6;  // original AIDCR Γ = γ I
  double sl_KD = 100.0;      // Slotine–Li K_D [N s/m]
  double sl_gamma = 300.0;   // Slotine–Li Γ = γ I

  double K1() const { return lambda * lambda; }
  double K2() const { return 2.0 * lambda; }
};

}  // namespace rfpt
