// The physical parameters of eq. 1 and their mapping to Θ (SPEC §1–2).
#pragma once

#include <array>

#include "plant/types.h"

namespace rfpt {

// One oscillator of eq. 1:
//   m q̈ + μ (q1² + q2² − c) q̇ + k q + β q³ + λ q⁵ = F + Fd
struct OscillatorParams {
  double mass;    // m [kg]
  double mu;      // μ [N/(m s)]
  double c;       // c [m²]
  double k;       // k [N/m]
  double beta;    // β [N/m³]
  double lambda;  // λ [N/m⁵]
};

// Column offsets of one axis's block in Θ = [m, μ, μ·c, k, β, λ] (eq. 2).
enum ThetaColumn : int {
  kMassCol = 0,
  kMuCol = 1,
  kMuCCol = 2,
  kKCol = 3,
  kBetaCol = 4,
  kLambdaCol = 5,
};

struct VdpParams {
  std::array<OscillatorParams, kDof> osc;

  // Θ of eq. 2.
  Theta theta() const;
  // The inverse of theta(); c = (μ·c)/μ, so μ must be non-zero.
  static VdpParams FromTheta(const Theta& theta);
};

// SPEC §2: the true plant and the controllers' initial model.
Theta TrueTheta();
Theta InitialModelTheta();

// Index of axis i's parameter column in Θ.
constexpr int ThetaIndex(int axis, ThetaColumn col) {
  return axis * kParamsPerAxis + col;
}

}  // namespace rfpt
