// One episode: a controller on the MuJoCo plant over a scenario.
//
// Cycle n (method §5): the disturbance model's Fd_n goes to qfrc_applied,
// then mj_step runs; inside it the first mjcb_control call has the sensor model
// turn the true q_n, q̇_n, q̈_{n−1} into the observation, the controller
// Compute cycle n from it and the nominal state, and the actuator model turn
// the commanded force into the applied one; any further call of the same step
// (RK4 stages, a renderer's mj_forward) re-applies the held applied force.
// The parts are sim/signal_models.h's (the paper's defaults unless the
// scenario asks for others). After the step the controller Advances (once), the
// realised q̈_n is kept for cycle n + 1, the metrics take cycle n, and every
// `trace_every` cycles a trace row is written. The plant's passive forces come
// from mjcb_passive.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "control/controller.h"
#include "plant/hooks.h"
#include "plant/plant.h"
#include "sim/cycle_sink.h"
#include "sim/divergence.h"
#include "sim/metrics.h"
#include "sim/scenario.h"
#include "sim/signal_models.h"

namespace rfpt {

struct Timing {
  double wall_s = 0;
  double ns_per_step = 0;
  double realtime_factor = 0;  // simulated seconds per wall second
};

struct EpisodeResult {
  std::string controller;
  std::string scenario;
  std::string plant;                // the plant type
  std::string position_unit = "m";  // of q and e: "m" or "rad"
  uint64_t seed = 0;                // of the random streams (method §9)
  uint64_t replicate = 0;
  double duration = 0;  // requested [s]
  long cycles = 0;      // requested N
  long cycles_run = 0;  // completed before the end or the divergence
  std::optional<double>
      diverged_at;  // t_n of the first non-finite state or force [s]
  std::string diverged_reason;
  Metrics metrics;
  Timing timing;
};

class Episode final : public StepHooks {
 public:
  // `trace` may be null (no trace). The scenario (and its plant) must outlive
  // the episode.
  Episode(const Scenario& scenario, std::unique_ptr<Controller> controller,
          CycleSink* trace = nullptr);
  // With other disturbance, sensor or actuator models than the scenario's
  // (a null member: the scenario's).
  Episode(const Scenario& scenario, std::unique_ptr<Controller> controller,
          CycleSink* trace, SignalModels models);
  ~Episode() override;

  // Runs cycle n; false once the run is over (all cycles done, or diverged).
  // Throws ControllerFailure when the controller refused to go on.
  bool Step();
  // Steps to the end and returns the result, with wall-clock timing; throws
  // Interrupted when a stop signal arrived (sim/stop.h). When
  // given, `cycles_done` is advanced every few thousand cycles (for progress
  // bars).
  EpisodeResult Run(std::atomic<long>* cycles_done = nullptr);
  // The result so far (metrics of the cycles run).
  EpisodeResult Result() const;

  bool done() const {
    return divergence_.diverged() || cycle_ >= total_cycles_;
  }
  long cycle() const { return cycle_; }
  long total_cycles() const { return total_cycles_; }
  double timestep() const { return h_; }
  const Controller& controller() const { return *controller_; }
  const mjData* data() const { return data_.get(); }
  const PlantModel& plant() const { return *plant_; }
  // State after the last step, for the renderer and tests.
  AxisVector q() const { return plant_->Positions(data_.get()); }
  AxisVector qd() const { return plant_->Velocities(data_.get()); }
  // The cycle-n values of the last completed cycle.
  NominalState last_nominal() const {
    return {obs_.q_nominal, obs_.qd_nominal, obs_.qdd_nominal};
  }
  const AxisVector& last_disturbance() const { return disturbance_; }
  // The force the engine got in the last cycle (the actuator model's output).
  const AxisVector& last_applied_force() const { return applied_force_; }
  const AxisVector& last_realised_acceleration() const { return qdd_realised_; }
  // How often the controller was asked for a new force, and how often the held
  // one was re-applied (extra mjcb_control calls within a step or from
  // mj_forward).
  long control_computations() const { return computations_; }
  long control_reapplications() const { return reapplications_; }

  // mj_forward on the episode's data, as a renderer would: the control callback
  // re-applies the held force and the controller's state does not advance.
  void Forward() { mj_forward(plant_->model(), data_.get()); }

  // StepHooks.
  void OnPassive(const mjModel* m, mjData* d) override;
  void OnControl(const mjModel* m, mjData* d) override;

 private:
  std::shared_ptr<const PlantModel> plant_;
  const Scenario& scenario_;
  std::unique_ptr<Controller> controller_;
  CycleSink* trace_;
  MjDataPtr data_;
  std::unique_ptr<HookBinding> binding_;

  double h_;
  long total_cycles_;
  long cycle_ = 0;
  bool awaiting_control_ =
      false;  // set before mj_step; the first mjcb_control clears it
  DivergenceMonitor divergence_;
  std::string failure_;  // set when the controller failed (ControllerFailure)
  long computations_ = 0;
  long reapplications_ = 0;

  std::unique_ptr<DisturbanceModel> disturbance_model_;  // null: the paper's
  std::unique_ptr<SensorModel> sensor_;                  // element, taken
  std::unique_ptr<ActuatorModel> actuator_;              // directly

  Observation obs_;     // what the sensor model made of the truth
  AxisVector q_true_;   // q_n, q̇_n of the engine, when a sensor model
  AxisVector qd_true_;  // stands between them and obs_.q, obs_.qd
  AxisVector* q_now_;   // the true q_n, q̇_n: q_true_, qd_true_ or, without
  AxisVector* qd_now_;  // a sensor model, obs_.q, obs_.qd (no copy)
  AxisVector e_true_;   // qN(t_n) − q_n: the metrics' error
  AxisVector disturbance_;
  bool saturated_ = false;    // the actuator model's verdict on F_n
  AxisVector applied_force_;  // what the actuator model made of it, held
                              // for every mjcb_control call of the step
  AxisVector q_after_;        // q_{n+1}, q̇_{n+1}: the divergence check's
  AxisVector qd_after_;
  AxisVector qdd_realised_;
  MetricsAccumulator metrics_;
  ModelErrorAccumulator model_err_;
  Timing timing_;
};

}  // namespace rfpt
