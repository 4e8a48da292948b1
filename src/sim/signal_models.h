// The three plug-in points between the engine and a controller in a control
// cycle (method §5; the robustness models of method §9 fill them):
//
//   DisturbanceModel  t_n ↦ Fd_n, applied to the plant (qfrc_applied);
//   SensorModel       the true (q_n, q̇_n, q̈_{n−1}) ↦ what the controller
//                     observes;
//   ActuatorModel     the commanded F_n ↦ the force the engine gets.
//
// Each is called exactly once per cycle, in cycle order, so a model may keep
// state (a delay line, a filter, a random stream). None may allocate per call.
// No model (a null pointer) is the paper's element: method §4's disturbance of
// the scenario, an exact sensor (the true q_n, q̇_n and the realised q̈_{n−1}),
// an ideal actuator (applied = commanded); the Episode then takes the direct
// path, with no call at all.
#pragma once

#include <memory>

#include "control/controller.h"
#include "core/axes.h"
#include "sim/scenario.h"

namespace rfpt {

class DisturbanceModel {
 public:
  virtual ~DisturbanceModel() = default;
  // Fd_n at cycle n, t = n h, into `force` (sized N).
  virtual void Force(long n, double t, AxisVector& force) = 0;
};

class SensorModel {
 public:
  virtual ~SensorModel() = default;
  // Fills obs.q, obs.qd and obs.qdd_prev of cycle n from the true state at the
  // start of the step and the realised acceleration of the step before.
  virtual void Measure(long n, const AxisVector& q, const AxisVector& qd,
                       const AxisVector& qdd_prev, Observation& obs) = 0;
};

class ActuatorModel {
 public:
  virtual ~ActuatorModel() = default;
  // The force applied at cycle n for the commanded one; true when an axis
  // is held at its force limit (method §9's sat_fraction counts those cycles).
  virtual bool Apply(long n, const AxisVector& commanded,
                     AxisVector& applied) = 0;
};

// Null members: the paper's element.
struct SignalModels {
  std::unique_ptr<DisturbanceModel> disturbance;
  std::unique_ptr<SensorModel> sensor;
  std::unique_ptr<ActuatorModel> actuator;
};

// The models a scenario asks for, null for the paper's element (today every
// scenario asks for the paper's; method §9's keys will fill these). The
// scenario must outlive them.
std::unique_ptr<DisturbanceModel> MakeDisturbanceModel(const Scenario& s);
std::unique_ptr<SensorModel> MakeSensorModel(const Scenario& s);
std::unique_ptr<ActuatorModel> MakeActuatorModel(const Scenario& s);

}  // namespace rfpt
