// The seven controllers of method §5, written once for any plant through its
// regressor Y only (method §8). `Model` supplies N, P, the fixed-size types of
// PlantTypes<N, P> and a static Y(q, q̇, v, a); it knows nothing of MuJoCo.
// Sizes are fixed at compile time: nothing here allocates per cycle.
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "control/controller.h"
#include "control/gram_schmidt_tuner.h"
#include "control/inertia.h"
#include "control/lyapunov_tuner.h"
#include "control/registry.h"
#include "control/rfpt.h"

namespace rfpt {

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

// What Slotine–Li keeps: Yr_{n−1} and s_{n−1}.
template <class Model>
struct SlotineLiState {
  typename Model::Theta theta_hat;
  bool has_previous = false;
  typename Model::Regressor yr = Model::Regressor::Zero();
  typename Model::Vec s = Model::Vec::Zero();
};

// pd keeps nothing but Θ̂_0.
template <class Model>
struct FixedModelState {
  typename Model::Theta theta_hat;
};

// The state machinery every controller shares: two buffers, the committed
// state of cycle n−1 and the one Compute stages for cycle n; Advance flips
// them, Reset puts both back to the state before cycle 0.
template <class Model, class StateT>
class ControllerBase : public Controller {
 public:
  using Vec = typename Model::Vec;
  using Theta = typename Model::Theta;
  using Regressor = typename Model::Regressor;
  using State = StateT;

  std::string_view name() const override { return info_.name; }
  void Reset() override {
    states_ = {initial_, initial_};
    committed_ = 0;
    record_ = CycleRecord(Model::kAxes);
  }
  void Advance() override { committed_ ^= 1; }
  std::span<const double> theta_hat() const override {
    return {state().theta_hat.data(), static_cast<size_t>(Model::kParams)};
  }
  const CycleRecord& last() const override { return record_; }

  // The committed state (tests).
  const State& state() const { return states_[committed_]; }

 protected:
  ControllerBase(const ControllerInfo& info, const ControllerConfig& config)
      : info_(info), gains_(config.gains), h_(config.timestep) {
    if (config.theta0.size() != Model::kParams) {
      throw std::invalid_argument(
          std::string(info.name) + ": the initial model has " +
          std::to_string(config.theta0.size()) + " parameters, the plant " +
          std::to_string(Model::kParams));
    }
    if (!(h_ > 0)) {
      throw std::invalid_argument(std::string(info.name) +
                                  ": the timestep must be positive");
    }
    CheckGains(info, gains_);
    initial_.theta_hat = config.theta0;
    Reset();
  }

  // The buffer Compute fills for cycle n, starting as a copy of cycle n−1's.
  State& Stage() const {
    State& next = states_[committed_ ^ 1];
    next = states_[committed_];
    return next;
  }

  // Step 1 of method §5: e, ė and r_d = q̈N + K1 e + K2 ė.
  void KinematicRule(const Observation& obs, Vec& e, Vec& ed,
                     Vec& r_desired) const {
    e = Vec(obs.q_nominal) - Vec(obs.q);
    ed = Vec(obs.qd_nominal) - Vec(obs.qd);
    r_desired = Vec(obs.qdd_nominal) + gains_.K1() * e + gains_.K2() * ed;
  }

  void Record(const Vec& e, const Vec& ed, const Vec& r_desired, const Vec& r,
              const Vec& force) const {
    record_.e = e;
    record_.ed = ed;
    record_.r_desired = r_desired;
    record_.r = r;
    record_.force = force;
  }

  const ControllerInfo& info_;
  GainValues gains_;
  double h_;
  State initial_;

 private:
  // Compute writes only the staged buffer and the record; both are outputs.
  mutable std::array<State, 2> states_;
  int committed_ = 0;
  mutable CycleRecord record_;
};

enum class AccelerationRule { kKinematic, kRfpt };
enum class ParameterTuner { kNone, kModifiedAidcr, kOriginalAidcr };

// ct, aidcr, maidcr, rfpt and rfpt-maidcr: an acceleration rule and a
// parameter tuner around F_n = Y(q_n, q̇_n, r_n) Θ̂_n.
template <class Model>
class InverseDynamicsController final
    : public ControllerBase<Model, InverseDynamicsState<Model>> {
  using Base = ControllerBase<Model, InverseDynamicsState<Model>>;
  using typename Base::Regressor;
  using typename Base::Vec;

 public:
  InverseDynamicsController(const ControllerInfo& info, AccelerationRule rule,
                            ParameterTuner tuner,
                            const ControllerConfig& config)
      : Base(info, config),
        rule_(rule),
        tuner_(tuner),
        rfpt_{config.gains[Gain::kRfptKc], config.gains[Gain::kRfptBc],
              config.gains[Gain::kRfptAc]} {
    const Eigen::Matrix2d p = LyapunovP(this->gains_.K1(), this->gains_.K2());
    p12_ = p(0, 1);
    p22_ = p(1, 1);
  }

  const CycleRecord& Compute(const Observation& obs) const override {
    const auto& prev = this->state();
    auto& next = this->Stage();
    const Vec q(obs.q), qd(obs.qd), qdd_prev(obs.qdd_prev);
    // 1. e, ė, r_d.
    Vec e, ed, r_desired;
    this->KinematicRule(obs, e, ed, r_desired);
    // 2. The acceleration command (eq. 6 with RFPT; r_0 = r_d,0).
    Vec r = r_desired;
    if (rule_ == AccelerationRule::kRfpt && prev.has_previous) {
      r = RfptNext<Model::kAxes>(rfpt_, prev.r, qdd_prev, r_desired);
    }
    // 3. Tuning from cycle n−1's record (Θ̂ unchanged at n = 0).
    if (prev.has_previous && tuner_ != ParameterTuner::kNone) {
      const Regressor y = Model::Y(prev.q, prev.qd, prev.qd, qdd_prev);
      const auto m_hat = InertiaFromRegressor<Model>(prev.q, prev.theta_hat);
      if (tuner_ == ParameterTuner::kModifiedAidcr) {  // eqs. 5 and 7
        // b = M̂(r − q̈) with M̂ as Θ̂ gives it (no clamp: nothing inverted).
        const Vec b = ApplyInertia<Model::kAxes>(m_hat, prev.r - qdd_prev);
        GramSchmidtUpdate(y, b, this->h_ * this->gains_[Gain::kMaidcrAlpha],
                          this->gains_[Gain::kMaidcrEpsilon], next.theta_hat);
      } else {  // original AIDCR: Φ = M̂⁻¹ Y, M̂ clamped where inverted
        const Vec s =
            LyapunovSliding<Model::kAxes>(prev.e, prev.ed, p12_, p22_);
        LyapunovUpdate(y, ClampedInertia<Model::kAxes>(m_hat).Solve(s),
                       this->h_ * this->gains_[Gain::kAidcrGamma],
                       next.theta_hat);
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
  AccelerationRule rule_;
  ParameterTuner tuner_;
  RfptParams rfpt_;
  double p12_ = 0;
  double p22_ = 0;
};

// pd: F = M̂(q_n; Θ̂_0)(K1 e + K2 ė), no model terms, no adaptation. It has no
// acceleration command; r is reported as r_d.
template <class Model>
class PdController final
    : public ControllerBase<Model, FixedModelState<Model>> {
  using Base = ControllerBase<Model, FixedModelState<Model>>;
  using typename Base::Vec;

 public:
  PdController(const ControllerInfo& info, const ControllerConfig& config)
      : Base(info, config) {}

  const CycleRecord& Compute(const Observation& obs) const override {
    Vec e, ed, r_desired;
    this->KinematicRule(obs, e, ed, r_desired);
    const Vec q(obs.q);
    const Vec force = ApplyInertia<Model::kAxes>(
        InertiaFromRegressor<Model>(q, this->initial_.theta_hat),
        this->gains_.K1() * e + this->gains_.K2() * ed);
    this->Record(e, ed, r_desired, r_desired, force);
    return this->last();
  }
};

// slotine-li (method §5):
//   q̇r = q̇N + Λe,  q̈r = q̈N + Λė,  s = q̇ − q̇r,  Yr = Y(q, q̇, q̇r, q̈r)
//   Θ̂_n = Θ̂_{n−1} − h Γ Yr_{n−1}ᵀ s_{n−1}   (n ≥ 1)
//   F_n = Yr_n Θ̂_n − K_D s_n
// It has no acceleration command; r is reported as r_d.
template <class Model>
class SlotineLiController final
    : public ControllerBase<Model, SlotineLiState<Model>> {
  using Base = ControllerBase<Model, SlotineLiState<Model>>;
  using typename Base::Regressor;
  using typename Base::Vec;

 public:
  SlotineLiController(const ControllerInfo& info,
                      const ControllerConfig& config)
      : Base(info, config) {}

  const CycleRecord& Compute(const Observation& obs) const override {
    const auto& prev = this->state();
    auto& next = this->Stage();
    const GainValues& g = this->gains_;
    Vec e, ed, r_desired;
    this->KinematicRule(obs, e, ed, r_desired);
    const double lambda = g[Gain::kLambda];
    const Vec qd(obs.qd);
    const Vec qd_ref = Vec(obs.qd_nominal) + lambda * e;
    const Vec qdd_ref = Vec(obs.qdd_nominal) + lambda * ed;
    const Vec s = qd - qd_ref;
    const Regressor yr = Model::Y(Vec(obs.q), qd, qd_ref, qdd_ref);
    if (prev.has_previous) {
      next.theta_hat.noalias() -=
          (this->h_ * g[Gain::kSlGamma]) * (prev.yr.transpose() * prev.s);
    }
    const Vec force = yr * next.theta_hat - g[Gain::kSlKD] * s;
    next.has_previous = true;
    next.yr = yr;
    next.s = s;
    this->Record(e, ed, r_desired, r_desired, force);
    return this->last();
  }
};

// The controller `name` for plant equations `Model`.
template <class Model>
std::unique_ptr<Controller> MakeControllerFor(std::string_view name,
                                              const ControllerConfig& config) {
  const ControllerInfo& info = ControllerNamed(name);
  using R = AccelerationRule;
  using T = ParameterTuner;
  auto id = [&](R rule, T tuner) -> std::unique_ptr<Controller> {
    return std::make_unique<InverseDynamicsController<Model>>(info, rule, tuner,
                                                              config);
  };
  switch (info.kind) {
    case ControllerKind::kPd:
      return std::make_unique<PdController<Model>>(info, config);
    case ControllerKind::kCt:
      return id(R::kKinematic, T::kNone);
    case ControllerKind::kAidcr:
      return id(R::kKinematic, T::kOriginalAidcr);
    case ControllerKind::kMaidcr:
      return id(R::kKinematic, T::kModifiedAidcr);
    case ControllerKind::kRfpt:
      return id(R::kRfpt, T::kNone);
    case ControllerKind::kRfptMaidcr:
      return id(R::kRfpt, T::kModifiedAidcr);
    case ControllerKind::kSlotineLi:
      return std::make_unique<SlotineLiController<Model>>(info, config);
  }
  throw std::logic_error("unhandled controller kind");
}

}  // namespace rfpt
