// The state machinery every built-in controller shares (method §5): two
// buffers, the committed state of cycle n−1 and the one Compute stages for
// cycle n; Advance flips them, Reset puts both back to the state before cycle
// 0. `Model` supplies N, P, the fixed-size types of PlantTypes<N, P> and a
// static Y(q, q̇, v, a); nothing here allocates per cycle.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "control/controller.h"

namespace rfpt {

// Throws std::invalid_argument naming the controller, the gain and the problem
// for the first value its spec refuses.
void CheckGains(std::string_view controller, const GainValues& gains);

template <class Model, class StateT>
class ControllerBase : public Controller {
 public:
  using Vec = typename Model::Vec;
  using Theta = typename Model::Theta;
  using Regressor = typename Model::Regressor;
  using State = StateT;

  std::string_view name() const override { return name_; }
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
  // `name` outlives the controller (a built-in's is a literal).
  ControllerBase(std::string_view name, const ControllerConfig& config)
      : name_(name), gains_(config.gains), h_(config.timestep) {
    if (config.theta0.size() != Model::kParams) {
      throw std::invalid_argument(
          std::string(name) + ": the initial model has " +
          std::to_string(config.theta0.size()) + " parameters, the plant " +
          std::to_string(Model::kParams));
    }
    if (!(h_ > 0)) {
      throw std::invalid_argument(std::string(name) +
                                  ": the timestep must be positive");
    }
    CheckGains(name, gains_);
    lambda_ = gains_["lambda"];
    k1_ = K1Of(lambda_);
    k2_ = K2Of(lambda_);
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
    r_desired = Vec(obs.qdd_nominal) + k1_ * e + k2_ * ed;
  }

  void Record(const Vec& e, const Vec& ed, const Vec& r_desired, const Vec& r,
              const Vec& force) const {
    record_.Set(e, ed, r_desired, r, force);
  }

  std::string_view name_;
  GainValues gains_;
  double h_;
  double lambda_ = 0, k1_ = 0, k2_ = 0;  // Λ, K1 = Λ², K2 = 2Λ
  State initial_;

 private:
  // Compute writes only the staged buffer and the record; both are outputs.
  mutable std::array<State, 2> states_;
  int committed_ = 0;
  mutable CycleRecord record_;
};

}  // namespace rfpt
