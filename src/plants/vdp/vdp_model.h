// Eq. 1 for N coupled van der Pol oscillators (method §1–2, §8.1), as pure
// math: no MuJoCo.
//
//   m_i q̈_i + μ_i (Σ_j q_j² − c_i) q̇_i + k_i q_i + β_i q_i³ + λ_i q_i⁵ = F_i +
//   Fd_i
//
// Θ holds six entries per oscillator, [m, μ, μ·c, k, β, λ] (eq. 2).
#pragma once

#include <array>

#include "plant/plant_types.h"

namespace rfpt {

inline constexpr int kVdpParamsPerAxis = 6;

// Column offsets of one oscillator's block in Θ.
enum VdpColumn : int {
  kVdpMass = 0,
  kVdpMu = 1,
  kVdpMuC = 2,
  kVdpK = 3,
  kVdpBeta = 4,
  kVdpLambda = 5,
};

constexpr int VdpThetaIndex(int axis, VdpColumn col) {
  return axis * kVdpParamsPerAxis + col;
}

template <int N>
struct VdpModel : PlantTypes<N, kVdpParamsPerAxis * N> {
  using Base = PlantTypes<N, kVdpParamsPerAxis * N>;
  using typename Base::Regressor;
  using typename Base::Theta;
  using typename Base::Vec;

  // Y(q, q̇, v, a) of method §8 for this plant: row i is nonzero only in its
  // own block, [a_i, v_i Σ_j q_j², −v_i, q_i, q_i³, q_i⁵] (eq. 3 with v in
  // q̇'s place), so that F + Fd = Y(q, q̇, q̇, q̈) Θ.
  static Regressor Y(const Vec& q, const Vec&, const Vec& v, const Vec& a) {
    double r2 = 0;
    for (int j = 0; j < N; ++j) r2 += q(j) * q(j);
    Regressor y = Regressor::Zero();
    for (int i = 0; i < N; ++i) {
      const double qi = q(i);
      const double qi3 = qi * qi * qi;
      y(i, VdpThetaIndex(i, kVdpMass)) = a(i);
      y(i, VdpThetaIndex(i, kVdpMu)) = v(i) * r2;
      y(i, VdpThetaIndex(i, kVdpMuC)) = -v(i);
      y(i, VdpThetaIndex(i, kVdpK)) = qi;
      y(i, VdpThetaIndex(i, kVdpBeta)) = qi3;
      y(i, VdpThetaIndex(i, kVdpLambda)) = qi3 * qi * qi;
    }
    return y;
  }

  // ∂(Y Θ)/∂a in closed form: Y's only a-dependent entries are the a_i in
  // the mass columns, so M = diag(m_1 … m_N), whatever q.
  static typename Base::Mat Inertia(const Vec&, const Theta& theta) {
    typename Base::Mat m = Base::Mat::Zero();
    for (int i = 0; i < N; ++i) m(i, i) = theta(VdpThetaIndex(i, kVdpMass));
    return m;
  }

  // Every term of eq. 1 except m q̈, for the true Θ:
  //   μ_i (Σ_j q_j² − c_i) q̇_i + k_i q_i + β_i q_i³ + λ_i q_i⁵.
  // The passive hook writes its negative into qfrc_passive.
  struct Oscillator {
    double mu, c, k, beta, lambda;
  };
  static Vec NonInertialForce(const std::array<Oscillator, N>& osc,
                              const Vec& q, const Vec& qd) {
    double r2 = 0;
    for (int j = 0; j < N; ++j) r2 += q(j) * q(j);
    Vec f;
    for (int i = 0; i < N; ++i) {
      const Oscillator& o = osc[i];
      const double qi = q(i);
      const double qi3 = qi * qi * qi;
      f(i) = o.mu * (r2 - o.c) * qd(i) + o.k * qi + o.beta * qi3 +
             o.lambda * qi3 * qi * qi;
    }
    return f;
  }
};

}  // namespace rfpt
