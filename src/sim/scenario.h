// A scenario: plant, duration, nominal trajectory, disturbance, initial model
// and gains (method §3–5).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "control/registry.h"
#include "plant/plant.h"
#include "sim/model_configs.h"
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

// N beyond this is refused outright (the count and t_n = n h stay exact).
inline constexpr double kMaxRepresentableCycles = 1e15;
// The default of --max-cycles: 1e9 cycles are about 75 GB of trace and 25 min
// of wall time at 1.5 µs a cycle on the paper's plant.
inline constexpr long kDefaultMaxCycles = 1'000'000'000;

// The smallest mass an initial model drawn with initial_model_error gets.
inline constexpr double kMinModelMass = 1e-6;

// How a run with an output folder writes its trace: trace.csv (text, the
// default), trace.h5 (HDF5, one chunked table) or none (summary only).
enum class TraceFormat { kCsv, kHdf5, kNone };
// "csv", "hdf5", "none" (nullopt for anything else), and back.
std::optional<TraceFormat> TraceFormatNamed(std::string_view name);
std::string_view TraceFormatName(TraceFormat format);

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path source;  // the TOML file, or empty when built in code
  std::shared_ptr<const PlantModel> plant;  // loaded from the model file
  double duration = 20.0;                   // [s]
  NominalTrajectory nominal;                // one sum per axis
  Disturbance disturbance;                  // method §4's, one sum per axis
  // Method §9 (all off by default): [[disturbance]] terms (then `disturbance`
  // above is off), the sensor and the actuator models, and the seed and
  // replicate that key every random stream.
  std::vector<DisturbanceTermSpec> disturbance_terms;
  SensorConfig sensor;
  ActuatorConfig actuator;
  uint64_t seed = 0;
  uint64_t replicate = 0;
  ParamVector theta0;  // the controllers' Θ̂_0 (nominal)
  // Method §9: relative σ of the per-replicate error drawn on theta0 (0: the
  // controllers start from theta0 exactly).
  double initial_model_error = 0;
  GainOverrides gains;  // for every controller ...
  std::map<std::string, GainOverrides, std::less<>>
      controller_gains;  // ... unless overridden per controller
  MetricWindows windows;
  int trace_every = 10;  // trace decimation [cycles]
  TraceFormat trace = TraceFormat::kCsv;

  // The Θ̂_0 the controllers start from: theta0, or with initial_model_error
  // σ > 0, theta0 ∘ (1 + σ ξ), ξ ~ N(0, I) from the stream
  // (seed, replicate, "initial_model_error"), positive parameters clamped
  // ≥ 1e-6 (method §9). The same for every controller of a replicate.
  ParamVector InitialModel() const;
  // The resolved, checked gains of `controller` (throws
  // std::invalid_argument).
  GainValues GainsFor(std::string_view controller) const;
  // The number of control cycles N = round(T/h) (method §3); throws
  // std::invalid_argument when N < 1 or beyond kMaxRepresentableCycles.
  long cycles() const;
  // round(T/h) unchecked (may be 0, huge or not finite).
  double cycle_count() const;
  // About how large trace.csv of this scenario gets [bytes].
  double TraceBytesEstimate() const;
};

// Throws std::invalid_argument naming the scenario, its cycle count, the limit
// and the trace size when s.cycles() > max_cycles (or s.cycles() throws).
void CheckRunLength(const Scenario& s, long max_cycles);

// Only the first `duration` seconds of `s` (0: all of it), then
// CheckRunLength. A duration longer than the scenario's (beyond rounding) is
// refused with std::invalid_argument(too_long()): its windows and disturbance
// were written for its own length, which `--set duration=T` changes.
void ShortenRun(Scenario& s, double duration, long max_cycles,
                const std::function<std::string()>& too_long);

// Method §3–4's defaults on the paper's plant: "nominal" (no disturbance) or
// "disturbed"; `plant` must be the coupled_vdp plant.
Scenario BuiltinScenario(bool disturbed,
                         std::shared_ptr<const PlantModel> plant);

}  // namespace rfpt
