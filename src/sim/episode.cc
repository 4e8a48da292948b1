// One episode: a controller on the MuJoCo plant over a scenario, cycle by
// cycle.
#include "sim/episode.h"

#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "sim/stop.h"
#include "util/format.h"

namespace rfpt {
namespace {

// MuJoCo's count of bad numbers it met (and reset the state for).
int BadNumberWarnings(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADCTRL].number;
}

}  // namespace

Episode::Episode(const Scenario& scenario,
                 std::unique_ptr<Controller> controller, CycleSink* trace)
    : Episode(scenario, std::move(controller), trace, SignalModels{}) {}

Episode::Episode(const Scenario& scenario,
                 std::unique_ptr<Controller> controller, CycleSink* trace,
                 SignalModels models)
    : plant_(scenario.plant),
      scenario_(scenario),
      controller_(std::move(controller)),
      trace_(trace),
      data_(plant_->MakeData()),
      h_(plant_->model()->opt.timestep),
      total_cycles_(scenario.cycles()),  // method §3: N = round(T/h) ≥ 1
      disturbance_model_(models.disturbance ? std::move(models.disturbance)
                                            : MakeDisturbanceModel(scenario)),
      sensor_(models.sensor ? std::move(models.sensor)
                            : MakeSensorModel(scenario)),
      actuator_(models.actuator ? std::move(models.actuator)
                                : MakeActuatorModel(scenario)),
      obs_(plant_->dof()),
      q_true_(AxisVector::Zero(plant_->dof())),
      qd_true_(AxisVector::Zero(plant_->dof())),
      e_true_(AxisVector::Zero(plant_->dof())),
      disturbance_(AxisVector::Zero(plant_->dof())),
      applied_force_(AxisVector::Zero(plant_->dof())),
      qdd_realised_(AxisVector::Zero(plant_->dof())),
      metrics_(scenario.windows, h_, total_cycles_),
      model_err_(*plant_, AsSpan(plant_->theta_true())) {
  q_now_ = sensor_ ? &q_true_ : &obs_.q;
  qd_now_ = sensor_ ? &qd_true_ : &obs_.qd;
  controller_->Reset();
  const NominalState start = scenario_.nominal.At(0.0);
  plant_->SetState(data_.get(), start.q, start.qd);
  obs_.q_nominal = start.q;  // sized once; Step evaluates into them
  obs_.qd_nominal = start.qd;
  obs_.qdd_nominal = start.qdd;
  binding_ = std::make_unique<HookBinding>(data_.get(), this);
}

Episode::~Episode() = default;

void Episode::OnPassive(const mjModel*, mjData* d) {
  plant_->AddPassiveForce(d);
}

void Episode::OnControl(const mjModel*, mjData* d) {
  if (awaiting_control_) {
    // The first call of this step: the state is the step's start state q_n,
    // q̇_n.
    awaiting_control_ = false;
    // Without a sensor model q_now_, q̇_now_ are obs_.q, obs_.qd: the
    // engine's state goes straight into the observation.
    plant_->ReadPositions(d, *q_now_);
    plant_->ReadVelocities(d, *qd_now_);
    if (sensor_) {
      sensor_->Measure(cycle_, q_true_, qd_true_, qdd_realised_, obs_);
    } else {
      obs_.qdd_prev = qdd_realised_;
    }
    // The controller's F_n (in its record, valid until its next Compute).
    const AxisVector& commanded = controller_->Compute(obs_).force;
    ++computations_;
    if (const std::string_view why = controller_->failure(); !why.empty()) {
      // Not thrown here: an exception must not cross MuJoCo's C frames. Step
      // throws once mj_step has returned.
      failure_ = "controller \"" + std::string(controller_->name()) +
                 "\" failed at cycle " + std::to_string(cycle_) +
                 " (t = " + Short(obs_.t) + " s): " + std::string(why);
      applied_force_.setZero();
      plant_->SetControl(d, applied_force_);
      return;
    }
    bool ok = divergence_.CheckForce(obs_.t, commanded);
    if (actuator_) {
      saturated_ = actuator_->Apply(cycle_, commanded, applied_force_);
      ok = ok && divergence_.CheckForce(obs_.t, applied_force_);
    } else {
      applied_force_ = commanded;
    }
    if (!ok) applied_force_.setZero();
  } else {
    ++reapplications_;
  }
  plant_->SetControl(d, applied_force_);
}

bool Episode::Step() {
  if (done()) return false;
  const mjModel* m = plant_->model();
  mjData* d = data_.get();
  const double t = static_cast<double>(cycle_) * h_;

  // The nominal state goes straight into the controller's observation.
  scenario_.nominal.EvalInto(t, obs_.q_nominal, obs_.qd_nominal,
                             obs_.qdd_nominal);
  if (disturbance_model_) {
    disturbance_model_->Force(cycle_, t, disturbance_);
  } else {
    disturbance_ = scenario_.disturbance.At(t);
  }
  plant_->SetAppliedForce(d, disturbance_);
  obs_.cycle = cycle_;
  obs_.t = t;

  const int bad_before = BadNumberWarnings(d);
  awaiting_control_ = true;
  mj_step(m, d);
  if (!failure_.empty()) throw ControllerFailure(failure_);
  // Cycle n is done for the controller, whatever the engine made of it.
  controller_->Advance();
  if (divergence_.diverged()) return false;

  // The state the step ended in, and the acceleration it realised: MuJoCo's
  // own under Euler, else the step's mean.
  plant_->ReadPositions(d, q_after_);
  plant_->ReadVelocities(d, qd_after_);
  if (m->opt.integrator == mjINT_EULER) {
    plant_->ReadAccelerations(d, qdd_realised_);
  } else {
    qdd_realised_ = (qd_after_ - *qd_now_) / h_;
  }
  if (!divergence_.CheckState(t, q_after_, qd_after_, qdd_realised_,
                              BadNumberWarnings(d) != bad_before)) {
    return false;  // MuJoCo reset the state on a bad number: the run ends here
  }

  const CycleRecord& rec = controller_->last();
  e_true_ = obs_.q_nominal - *q_now_;
  metrics_.Add(cycle_, e_true_, rec, applied_force_, saturated_);
  model_err_.Add(cycle_, *q_now_, *qd_now_, qdd_realised_, *controller_);
  if (trace_ != nullptr && cycle_ % scenario_.trace_every == 0) {
    trace_->Write({t, q_now_, qd_now_, &e_true_, &qdd_realised_, &rec,
                   &disturbance_, &obs_, &applied_force_,
                   controller_->theta_hat()});
  }
  ++cycle_;
  return !done();
}

EpisodeResult Episode::Run(std::atomic<long>* cycles_done) {
  constexpr long kProgressEvery = 4096;
  // A stop signal is seen within 512 cycles (0.05 s simulated at h = 1e-4 s),
  // and before the first: a run shorter than that still stops.
  constexpr long kStopCheckEvery = 512;
  ThrowIfStopRequested();
  const auto start = std::chrono::steady_clock::now();
  const long first = cycle_;
  long reported = cycle_;
  while (Step()) {
    if ((cycle_ & (kStopCheckEvery - 1)) == 0) ThrowIfStopRequested();
    if (cycles_done != nullptr && cycle_ - reported >= kProgressEvery) {
      cycles_done->fetch_add(cycle_ - reported, std::memory_order_relaxed);
      reported = cycle_;
    }
  }
  if (cycles_done != nullptr) {
    // A diverged run counts as finished.
    cycles_done->fetch_add(total_cycles_ - reported, std::memory_order_relaxed);
  }
  const auto stop = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(stop - start).count();
  const long steps = cycle_ - first;
  timing_.wall_s = wall;
  timing_.ns_per_step =
      steps > 0 ? wall * 1e9 / static_cast<double>(steps) : 0.0;
  timing_.realtime_factor =
      wall > 0 ? static_cast<double>(steps) * h_ / wall : 0.0;
  return Result();
}

EpisodeResult Episode::Result() const {
  EpisodeResult r;
  r.controller = std::string(controller_->name());
  r.scenario = scenario_.name;
  r.plant = plant_->type_name();
  r.position_unit = plant_->axes()[0].unit;
  r.seed = scenario_.seed;
  r.replicate = scenario_.replicate;
  r.duration = scenario_.duration;
  r.cycles = total_cycles_;
  r.cycles_run = cycle_;
  if (divergence_.diverged()) {
    r.diverged_at = divergence_.at();
    r.diverged_reason = divergence_.reason();
  }
  r.metrics =
      metrics_.Finish(controller_->theta_hat(), AsSpan(plant_->theta_true()));
  r.metrics.model_err = model_err_.Value();
  r.timing = timing_;
  return r;
}

}  // namespace rfpt
