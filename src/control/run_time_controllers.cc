// The built-in controllers at run-time sizes (method §5 and §8 on
// PlantEquations' arrays): each built-in definition's For<RunTimeSizes> is a
// partial specialisation of its fixed-size template, so builtins.h stays the
// one list of built-ins.
//
// Nothing on the per-cycle path allocates: N-vectors are core/axes.h's inline
// AxisVector; Θ̂ and the N × P regressors are heap buffers sized in the
// constructor, and every product goes straight into one of them (noalias), so
// Eigen never makes a heap temporary.
#include "control/run_time_controllers.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "control/builtins.h"
#include "control/plant_equations.h"

namespace rfpt {
namespace {

// The Model tag of the run-time-sized implementations.
struct RunTimeSizes {};

using Vec = AxisVector;     // N entries, inline
using Theta = ParamVector;  // P entries, sized once
using Regressor =           // N × P, sized once; rows contiguous (the tuners)
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using InertiaMatrix =  // N × N, inline (EvalInertia's row-major layout)
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                  kMaxAxes, kMaxAxes>;

// What every run-time controller shares: the plant's array interface, the
// gains of the kinematic rule, Θ̂_0, the record, and method §5's two-buffer
// state (the committed cycle n−1 and the one Compute stages for cycle n).
template <class State>
class RunTimeController : public Controller {
 public:
  std::string_view name() const override { return name_; }
  void Reset() override {
    states_[0] = initial_;
    states_[1] = initial_;
    committed_ = 0;
    record_ = CycleRecord(n_);
    failure_.clear();
  }
  void Advance() override { committed_ ^= 1; }
  std::span<const double> theta_hat() const override {
    const Theta& t = states_[committed_].theta_hat;
    return {t.data(), static_cast<size_t>(t.size())};
  }
  const CycleRecord& last() const override { return record_; }

 protected:
  RunTimeController(std::string_view name, const ControllerConfig& config,
                    const PlantEquations& plant)
      : name_(name),
        plant_(plant),
        n_(plant.axis_count()),
        p_(plant.param_count()),
        gains_(config.gains),
        h_(config.timestep),
        zero_(Vec::Zero(std::min(plant.axis_count(), kMaxAxes))),
        y_(plant.axis_count(), plant.param_count()) {
    const std::string who(name);
    if (n_ < 1 || n_ > kMaxAxes) {
      throw std::invalid_argument(who + ": the plant has " +
                                  std::to_string(n_) +
                                  " axes; a run takes 1 to " +
                                  std::to_string(kMaxAxes) + " (core/axes.h)");
    }
    if (config.theta0.size() != p_) {
      throw std::invalid_argument(who + ": the initial model has " +
                                  std::to_string(config.theta0.size()) +
                                  " parameters, the plant " +
                                  std::to_string(p_));
    }
    if (!(h_ > 0)) {
      throw std::invalid_argument(who + ": the timestep must be positive");
    }
    CheckGains(name, gains_);
    lambda_ = gains_["lambda"];
    k1_ = K1Of(lambda_);
    k2_ = K2Of(lambda_);
  }

  // The subclass's constructor, once initial_ is complete (sized and Θ̂_0).
  void Start() { Reset(); }

  const State& Committed() const { return states_[committed_]; }
  // The buffer Compute fills for cycle n; the caller writes every member.
  State& Staged() const { return states_[committed_ ^ 1]; }

  // Step 1 of method §5: e, ė and r_d = q̈N + K1 e + K2 ė.
  void KinematicRule(const Observation& obs, Vec& e, Vec& ed,
                     Vec& r_desired) const {
    e = obs.q_nominal - obs.q;
    ed = obs.qd_nominal - obs.qd;
    r_desired = obs.qdd_nominal + k1_ * e + k2_ * ed;
  }

  // Y(q, q̇, v, a) into y.
  void EvalY(const Vec& q, const Vec& qd, const Vec& v, const Vec& a,
             Regressor& y) const {
    plant_.EvalRegressor(q.data(), qd.data(), v.data(), a.data(), y.data());
  }

  // M̂(q; Θ) x = Y(q, 0, 0, x) Θ − Y(q, 0, 0, 0) Θ (method §8: Y is affine in
  // a, M̂ its coefficient), into out; uses y_.
  void ApplyModelInertia(const Vec& q, const Theta& theta, const Vec& x,
                         Vec& out) const {
    Vec base(n_);
    EvalY(q, zero_, zero_, zero_, y_);
    base.noalias() = y_ * theta;
    EvalY(q, zero_, zero_, x, y_);
    out.resize(n_);
    out.noalias() = y_ * theta;
    out -= base;
  }

  void Record(const Vec& e, const Vec& ed, const Vec& r_desired, const Vec& r,
              const Vec& force) const {
    record_.Set(e, ed, r_desired, r, force);
  }

  std::string_view name_;
  const PlantEquations& plant_;
  int n_, p_;
  GainValues gains_;
  double h_;
  double lambda_ = 0, k1_ = 0, k2_ = 0;  // Λ, K1 = Λ², K2 = 2Λ
  Vec zero_;
  State initial_;
  mutable Regressor y_;  // Compute's scratch regressor

 private:
  mutable std::array<State, 2> states_;
  int committed_ = 0;
  mutable CycleRecord record_;
};

// What the inverse-dynamics controllers keep from cycle n−1 to cycle n.
struct InverseDynamicsRunTimeState {
  Theta theta_hat;             // Θ̂_{n−1}
  bool has_previous = false;   // false before cycle 0
  Vec q, qd, e, ed, r, force;  // of cycle n−1 (F_{n−1} too)
};

// Eq. 6 (method §5 step 2), as control/rfpt.h's RfptNext.
Vec RfptStep(const RfptParams& p, const Vec& r_prev, const Vec& qdd_prev,
             const Vec& r_desired) {
  const Vec h = qdd_prev - r_desired;
  const double norm = h.norm();
  if (norm == 0.0) return r_prev;
  const double B = p.Bc * RfptSigmoid(p.Ac * norm);
  return (1.0 + B) * r_prev + (B * p.Kc / norm) * h;
}

// Eqs. 5 and 7 as control/gram_schmidt_tuner.h's GramSchmidtUpdate, on the
// rows of y and on b in place (both are scratch). Each row's ‖ỹ_j‖² is taken
// once, when the row is final (the fixed-size version takes the same number
// again for every later row).
void GramSchmidtInPlace(Regressor& y, Vec& b, double h_alpha, double epsilon,
                        Theta& theta_hat) {
  const int n = static_cast<int>(y.rows());
  Vec norm_sq(n);
  norm_sq(0) = y.row(0).squaredNorm();
  for (int i = 1; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      const double c = y.row(j).dot(y.row(i)) / (norm_sq(j) + epsilon);
      y.row(i) -= c * y.row(j);
      b(i) -= c * b(j);
    }
    norm_sq(i) = y.row(i).squaredNorm();
  }
  for (int i = 0; i < n; ++i) {
    theta_hat +=
        (h_alpha * b(i) / (norm_sq(i) + epsilon)) * y.row(i).transpose();
  }
}

}  // namespace

// ct, aidcr, maidcr, rfpt, rfpt-maidcr (control/inverse_dynamics.h).
template <AccelerationRule kRule, ParameterTuner kTuner>
class InverseDynamicsController<RunTimeSizes, kRule, kTuner> final
    : public RunTimeController<InverseDynamicsRunTimeState> {
  using Base = RunTimeController<InverseDynamicsRunTimeState>;

 public:
  InverseDynamicsController(std::string_view name,
                            const ControllerConfig& config,
                            const PlantEquations& plant)
      : Base(name, config, plant),
        own_(InverseDynamicsGains::Read<kRule, kTuner>(gains_, k1_, k2_)) {
    initial_.theta_hat = config.theta0;
    for (Vec* v : {&initial_.q, &initial_.qd, &initial_.e, &initial_.ed,
                   &initial_.r, &initial_.force}) {
      *v = Vec::Zero(n_);
    }
    Start();
  }

  const CycleRecord& Compute(const Observation& obs) const override {
    const InverseDynamicsRunTimeState& prev = Committed();
    InverseDynamicsRunTimeState& next = Staged();
    // 1. e, ė, r_d.
    Vec e, ed, r_desired;
    KinematicRule(obs, e, ed, r_desired);
    // 2. The acceleration command (eq. 6 with RFPT; r_0 = r_d,0).
    Vec r = r_desired;
    if constexpr (kRule == AccelerationRule::kRfpt) {
      if (prev.has_previous) {
        r = RfptStep(own_.rfpt, prev.r, obs.qdd_prev, r_desired);
      }
    }
    // 3. Tuning from cycle n−1's record (Θ̂ unchanged at n = 0).
    next.theta_hat = prev.theta_hat;
    if constexpr (kTuner != ParameterTuner::kNone) {
      if (prev.has_previous) {
        EvalY(prev.q, prev.qd, prev.qd, obs.qdd_prev, y_);
        if constexpr (kTuner == ParameterTuner::kModifiedAidcr) {
          // b = M̂(q_{n−1}; Θ̂_{n−1})(r_{n−1} − q̈_{n−1}), M̂ as Θ̂ gives it:
          // Y is affine in a, so that is Y(…, r_{n−1})Θ̂_{n−1} −
          // Y(…, q̈_{n−1})Θ̂_{n−1}, and the first term is the force F_{n−1}
          // this controller commanded (no second evaluation of Y).
          Vec b(n_);
          b.noalias() = y_ * prev.theta_hat;
          b = prev.force - b;
          GramSchmidtInPlace(y_, b, h_ * own_.alpha, own_.epsilon,
                             next.theta_hat);
        } else {  // original AIDCR: Φ = M̂⁻¹ Y, M̂ clamped where inverted
          const Vec s = own_.p12 * prev.e + own_.p22 * prev.ed;
          InertiaMatrix m(n_, n_);
          plant_.EvalInertia(prev.q.data(), prev.theta_hat.data(), true,
                             m.data());
          const Eigen::LLT<InertiaMatrix> llt(m);
          const Vec m_inv_s = llt.solve(s);
          next.theta_hat.noalias() +=
              (h_ * own_.gamma) * (y_.transpose() * m_inv_s);
        }
      }
    }
    // 4. F_n = Y(q_n, q̇_n, r_n) Θ̂_n.
    EvalY(obs.q, obs.qd, obs.qd, r, y_);
    Vec force(n_);
    force.noalias() = y_ * next.theta_hat;

    next.has_previous = true;
    next.q = obs.q;
    next.qd = obs.qd;
    next.e = e;
    next.ed = ed;
    next.r = r;
    next.force = force;
    Record(e, ed, r_desired, r, force);
    return last();
  }

 private:
  InverseDynamicsGains own_;  // the rule's and the tuner's gains
};

namespace {
struct FixedModelRunTimeState {
  Theta theta_hat;  // Θ̂_0, always
};
struct SlotineLiRunTimeState {
  Theta theta_hat;
  bool has_previous = false;
  Regressor yr;  // Yr_{n−1}
  Vec s;         // s_{n−1}
};
}  // namespace

// pd (control/pd.h): F = M̂(q_n; Θ̂_0)(K1 e + K2 ė).
template <>
class PdController<RunTimeSizes> final
    : public RunTimeController<FixedModelRunTimeState> {
  using Base = RunTimeController<FixedModelRunTimeState>;

 public:
  PdController(std::string_view name, const ControllerConfig& config,
               const PlantEquations& plant)
      : Base(name, config, plant) {
    initial_.theta_hat = config.theta0;
    Start();
  }

  const CycleRecord& Compute(const Observation& obs) const override {
    Vec e, ed, r_desired;
    KinematicRule(obs, e, ed, r_desired);
    const Vec x = k1_ * e + k2_ * ed;
    Vec force;
    ApplyModelInertia(obs.q, initial_.theta_hat, x, force);
    Record(e, ed, r_desired, r_desired, force);
    return last();
  }
};

// slotine-li (control/slotine_li.h).
template <>
class SlotineLiController<RunTimeSizes> final
    : public RunTimeController<SlotineLiRunTimeState> {
  using Base = RunTimeController<SlotineLiRunTimeState>;

 public:
  SlotineLiController(std::string_view name, const ControllerConfig& config,
                      const PlantEquations& plant)
      : Base(name, config, plant),
        kd_(gains_["sl_KD"]),
        gamma_(gains_["sl_gamma"]) {
    initial_.theta_hat = config.theta0;
    initial_.yr = Regressor::Zero(n_, p_);
    initial_.s = Vec::Zero(n_);
    Start();
  }

  const CycleRecord& Compute(const Observation& obs) const override {
    const SlotineLiRunTimeState& prev = Committed();
    SlotineLiRunTimeState& next = Staged();
    Vec e, ed, r_desired;
    KinematicRule(obs, e, ed, r_desired);
    const Vec qd_ref = obs.qd_nominal + lambda_ * e;
    const Vec qdd_ref = obs.qdd_nominal + lambda_ * ed;
    const Vec s = obs.qd - qd_ref;
    EvalY(obs.q, obs.qd, qd_ref, qdd_ref, next.yr);
    next.theta_hat = prev.theta_hat;
    if (prev.has_previous) {
      next.theta_hat.noalias() -=
          (h_ * gamma_) * (prev.yr.transpose() * prev.s);
    }
    Vec force(n_);
    force.noalias() = next.yr * next.theta_hat;
    force -= kd_ * s;
    next.has_previous = true;
    next.s = s;
    Record(e, ed, r_desired, r_desired, force);
    return last();
  }

 private:
  double kd_, gamma_;
};

std::unique_ptr<Controller> MakeRunTimeBuiltin(std::string_view name,
                                               const ControllerConfig& config,
                                               const PlantEquations& plant) {
  return MakeBuiltinAs<RunTimeSizes>(name, config, plant);
}

}  // namespace rfpt
