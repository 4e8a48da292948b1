// ct, aidcr, maidcr, rfpt and rfpt-maidcr (method §5): an acceleration rule
// and a parameter tuner around F_n = Y(q_n, q̇_n, r_n) Θ̂_n, written once for
// any plant through its regressor Y only (method §8).
#pragma once

#include "control/builtin_gains.h"
#include "control/controller_base.h"
#include "control/gram_schmidt_tuner.h"
#include "control/inertia.h"
#include "control/lyapunov_tuner.h"
#include "control/rfpt.h"

namespace rfpt {

enum class AccelerationRule { kKinematic, kRfpt };
enum class ParameterTuner { kNone, kModifiedAidcr, kOriginalAidcr };

// The gains of the acceleration rule and the tuner, read once when a
// controller is built (the fixed-size and the run-time implementations share
// them); only those of the configured rule and tuner are read.
struct InverseDynamicsGains {
  RfptParams rfpt;                     // the RFPT rule's
  double alpha = 0, epsilon = 0;       // the modified AIDCR's
  double gamma = 0, p12 = 0, p22 = 0;  // the original AIDCR's (P of eq. 9)

  template <AccelerationRule kRule, ParameterTuner kTuner>
  static InverseDynamicsGains Read(const GainValues& g, double k1, double k2) {
    InverseDynamicsGains r;
    if constexpr (kRule == AccelerationRule::kRfpt) {
      r.rfpt = {g["rfpt_Kc"], g["rfpt_Bc"], g["rfpt_Ac"]};
    }
    if constexpr (kTuner == ParameterTuner::kModifiedAidcr) {
      r.alpha = g["maidcr_alpha"];
      r.epsilon = g["maidcr_epsilon"];
    }
    if constexpr (kTuner == ParameterTuner::kOriginalAidcr) {
      r.gamma = g["aidcr_gamma"];
      const Eigen::Matrix2d p = LyapunovP(k1, k2);
      r.p12 = p(0, 1);
      r.p22 = p(1, 1);
    }
    return r;
  }
};

// What the inverse-dynamics controllers keep from cycle n−1 to cycle n.
template <class Model>
struct InverseDynamicsState {
  using Vec = typename Model::Vec;
  typename Model::Theta theta_hat;        // Θ̂ of the last committed cycle
  bool has_previous = false;              // false before cycle 0
  Vec q = Vec::Zero(), qd = Vec::Zero();  // q_{n−1}, q̇_{n−1}
  Vec e = Vec::Zero(), ed = Vec::Zero();  // e_{n−1}, ė_{n−1}
  Vec r = Vec::Zero();                    // r_{n−1}
};

template <class Model, AccelerationRule kRule, ParameterTuner kTuner>
class InverseDynamicsController final
    : public ControllerBase<Model, InverseDynamicsState<Model>> {
  using Base = ControllerBase<Model, InverseDynamicsState<Model>>;
  using typename Base::Regressor;
  using typename Base::Vec;

 public:
  InverseDynamicsController(std::string_view name,
                            const ControllerConfig& config)
      : Base(name, config),
        own_(InverseDynamicsGains::Read<kRule, kTuner>(this->gains_, this->k1_,
                                                       this->k2_)) {}

  const CycleRecord& Compute(const Observation& obs) const override {
    const auto& prev = this->state();
    auto& next = this->Stage();
    const Vec q(obs.q), qd(obs.qd), qdd_prev(obs.qdd_prev);
    // 1. e, ė, r_d.
    Vec e, ed, r_desired;
    this->KinematicRule(obs, e, ed, r_desired);
    // 2. The acceleration command (eq. 6 with RFPT; r_0 = r_d,0).
    Vec r = r_desired;
    if constexpr (kRule == AccelerationRule::kRfpt) {
      if (prev.has_previous) {
        r = RfptNext<Model::kAxes>(own_.rfpt, prev.r, qdd_prev, r_desired);
      }
    }
    // 3. Tuning from cycle n−1's record (Θ̂ unchanged at n = 0).
    if constexpr (kTuner != ParameterTuner::kNone) {
      if (prev.has_previous) {
        const Regressor y = Model::Y(prev.q, prev.qd, prev.qd, qdd_prev);
        const auto m_hat = InertiaFromRegressor<Model>(prev.q, prev.theta_hat);
        if constexpr (kTuner == ParameterTuner::kModifiedAidcr) {
          // Eqs. 5 and 7: b = M̂(r − q̈) with M̂ as Θ̂ gives it (no clamp:
          // nothing is inverted).
          const Vec b = ApplyInertia<Model::kAxes>(m_hat, prev.r - qdd_prev);
          GramSchmidtUpdate(y, b, this->h_ * own_.alpha, own_.epsilon,
                            next.theta_hat);
        } else {  // original AIDCR: Φ = M̂⁻¹ Y, M̂ clamped where inverted
          const Vec s = LyapunovSliding<Model::kAxes>(prev.e, prev.ed, own_.p12,
                                                      own_.p22);
          LyapunovUpdate(y, ClampedInertia<Model::kAxes>(m_hat).Solve(s),
                         this->h_ * own_.gamma, next.theta_hat);
        }
      }
    }
    // 4. F_n = Y(q_n, q̇_n, r_n) Θ̂_n.
    const Vec force = Model::Y(q, qd, qd, r) * next.theta_hat;

    next.has_previous = true;
    next.q = q;
    next.qd = qd;
    next.e = e;
    next.ed = ed;
    next.r = r;
    this->Record(e, ed, r_desired, r, force);
    return this->last();
  }

 private:
  InverseDynamicsGains own_;  // the rule's and the tuner's gains
};

namespace builtin {

template <class Model>
using Ct = InverseDynamicsController<Model, AccelerationRule::kKinematic,
                                     ParameterTuner::kNone>;
template <class Model>
using Aidcr = InverseDynamicsController<Model, AccelerationRule::kKinematic,
                                        ParameterTuner::kOriginalAidcr>;
template <class Model>
using Maidcr = InverseDynamicsController<Model, AccelerationRule::kKinematic,
                                         ParameterTuner::kModifiedAidcr>;
template <class Model>
using Rfpt = InverseDynamicsController<Model, AccelerationRule::kRfpt,
                                       ParameterTuner::kNone>;
template <class Model>
using RfptMaidcr = InverseDynamicsController<Model, AccelerationRule::kRfpt,
                                             ParameterTuner::kModifiedAidcr>;

namespace g = builtin_gains;

struct CtDefinition {
  static constexpr std::string_view kName = "ct";
  static constexpr std::string_view kDescription =
      "computed torque with the fixed initial model";
  static std::vector<GainSpec> Gains() { return {g::Lambda()}; }
  template <class Model>
  using For = Ct<Model>;
};

struct AidcrDefinition {
  static constexpr std::string_view kName = "aidcr";
  static constexpr std::string_view kDescription =
      "adaptive inverse dynamics, original Lyapunov tuner (paper's baseline)";
  static std::vector<GainSpec> Gains() {
    return {g::Lambda(), g::AidcrGamma()};
  }
  template <class Model>
  using For = Aidcr<Model>;
};

struct MaidcrDefinition {
  static constexpr std::string_view kName = "maidcr";
  static constexpr std::string_view kDescription =
      "modified AIDCR: Gram-Schmidt tuner, kinematic rule (paper Figs. 4-8)";
  static std::vector<GainSpec> Gains() {
    return {g::Lambda(), g::MaidcrAlpha(), g::MaidcrEpsilon()};
  }
  template <class Model>
  using For = Maidcr<Model>;
};

struct RfptDefinition {
  static constexpr std::string_view kName = "rfpt";
  static constexpr std::string_view kDescription =
      "RFPT-deformed command with the fixed initial model";
  static std::vector<GainSpec> Gains() {
    return {g::Lambda(), g::RfptKc(), g::RfptBc(), g::RfptAc()};
  }
  template <class Model>
  using For = Rfpt<Model>;
};

struct RfptMaidcrDefinition {
  static constexpr std::string_view kName = "rfpt-maidcr";
  static constexpr std::string_view kDescription =
      "RFPT together with the modified AIDCR (the paper's symbiosis, Figs. "
      "1-3, 9-11)";
  static std::vector<GainSpec> Gains() {
    return {g::Lambda(), g::RfptKc(),      g::RfptBc(),
            g::RfptAc(), g::MaidcrAlpha(), g::MaidcrEpsilon()};
  }
  template <class Model>
  using For = RfptMaidcr<Model>;
};

}  // namespace builtin
}  // namespace rfpt
