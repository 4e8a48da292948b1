// The names a reader of results needs, written by the code that defines them:
// a plant's axes, parameters (units, true Θ, Θ̂_0) and trace columns; a
// scenario's plant, duration and disturbance window; the controllers in
// registry order. `rfptbench describe --json` and compare's summary.json both
// use these, so tools/*.py never retype them.
#pragma once

#include <span>

#include "io/json.h"
#include "plant/plant.h"
#include "sim/scenario.h"

namespace rfpt {

// The keys of one plant object (the caller opens and closes it): "name",
// "model" (the MJCF it was loaded from), "timestep_s", "axes", "parameters",
// "theta_true", "theta_initial", "initial_theta_err", "physical_parameters"
// (the names [plant] scale takes), "scale" (its factors; {} for a model file
// as it is), "trace_columns" and "trace_column_groups" (the same columns by
// quantity, TraceColumnGroups: {"t": ["t_s"], "qN": [...], ..., "theta": [...]}).
void WritePlantFields(JsonWriter& w, const PlantModel& plant);

// One scenario object: "name" (for a shipped one the name -s takes,
// "arm6/nominal" for scenarios/arm6/nominal.toml), "plant", "model",
// "description", "duration_s", "scale" and "theta_true" (its plant's, after
// [plant] scale), "initial_model_error", "disturbance" {enabled, start_s,
// end_s}, "windows" (method §6).
void WriteScenarioJson(JsonWriter& w, const Scenario& s);

// An array of controller names in registry order (the order of every table).
void WriteControllerNames(JsonWriter& w);

}  // namespace rfpt
