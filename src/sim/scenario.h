// A scenario: plant, duration, nominal trajectory, disturbance, initial model
// and gains (method §3–5).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "control/registry.h"
#include "plant/plant.h"
#include "sim/trajectory.h"

namespace rfpt {

// Time windows of method §6's metrics.
struct MetricWindows {
  double early_end = 2.0;       // rms_e_early, rms_def_early: t < early_end
  double late_fraction = 0.25;  // rms_e_late: the last 25 % of the run
  double def_late_span = 2.0;   // rms_def_late: the last 2 s
  double window_start = 4.0;    // rms_e_window: window_start ≤ t < window_end
  double window_end = 8.0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path source;  // the TOML file, or empty when built in code
  std::shared_ptr<const PlantModel> plant;  // loaded from the model file
  double duration = 20.0;                   // [s]
  NominalTrajectory nominal;                // one sum per axis
  Disturbance disturbance;                  // one sum per axis
  ParamVector theta0;                       // the controllers' Θ̂_0
  GainOverrides gains;                      // for every controller ...
  std::map<std::string, GainOverrides, std::less<>>
      controller_gains;  // ... unless overridden per controller
  MetricWindows windows;
  int trace_every = 10;  // trace decimation [cycles]

  // The resolved, checked gains of `controller` (throws
  // std::invalid_argument).
  GainValues GainsFor(std::string_view controller) const;
  // The number of control cycles N = round(T/h) (method §3).
  long cycles() const;
};

// Method §3–4's defaults on the paper's plant: "nominal" (no disturbance) or
// "disturbed"; `plant` must be the coupled_vdp plant.
Scenario BuiltinScenario(bool disturbed,
                         std::shared_ptr<const PlantModel> plant);

}  // namespace rfpt
