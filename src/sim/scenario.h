// A scenario: model, duration, nominal trajectory, disturbance, initial model
// and gains.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "control/gains.h"
#include "plant/types.h"
#include "sim/trajectory.h"

namespace rfpt {

// Time windows of SPEC §6's metrics.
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
  std::filesystem::path
      source;  // the TOML file, or empty for a built-in scenario
  std::filesystem::path model;  // the MJCF plant
  double duration = 20.0;       // [s]
  NominalTrajectory nominal;
  Disturbance disturbance;
  Theta theta0;           // the controllers' initial model Θ̂_0
  ControllerGains gains;  // for every controller ...
  std::map<std::string, ControllerGains, std::less<>>
      controller_gains;  // ... unless overridden
  MetricWindows windows;
  int trace_every = 10;  // trace decimation [cycles]

  const ControllerGains& GainsFor(std::string_view controller) const {
    const auto it = controller_gains.find(controller);
    return it == controller_gains.end() ? gains : it->second;
  }
};

// SPEC §3–4's defaults: "nominal" (no disturbance) or "disturbed". `model` is
// the plant file.
Scenario BuiltinScenario(bool disturbed, const std::filesystem::path& model);

}  // namespace rfpt
