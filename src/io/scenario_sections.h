// The section readers of a scenario file: each reads one table ([nominal]'s
// sums of sines, [[disturbance]], [sensor], [actuator], [plant],
// [initial_model], [gains], [metrics]) strictly into the Scenario: those of
// the first pass without a plant, those of the second with the plant bound
// (io/scenario_file.h).
#pragma once

#include <string>
#include <string_view>

#include "control/registry.h"
#include "io/schema_reader.h"
#include "sim/scenario.h"

namespace rfpt {

// A sum of sines at parent[key]: [{ sin = a, omega = w, phase = φ },
// { cos = a, omega = w }, { const = a }]; empty when absent.
SineSum ReadSines(const SchemaReader& r, const toml::table& parent,
                  const std::string& path, std::string_view key);

// [gains] (controller == nullptr: gains shared by every controller that
// declares them) or [gains.<controller>] (only that controller's gains),
// checked against the gains' declarations.
void ReadGains(const SchemaReader& r, const toml::table& t,
               const std::string& path, const ControllerDefinition* controller,
               GainOverrides& out);

// The first pass's sections (no plant; s.duration read).

// [plant] (method §9's mismatch): its keys, initial_model_error, and that
// `scale` is a table.
void ReadPlantSettings(const SchemaReader& r, const toml::table& root,
                       Scenario& s);
// [sensor] and [actuator] (method §9): their keys, and the values that are not
// per axis.
void ReadSignalModelSettings(const SchemaReader& r, const toml::table& root,
                             Scenario& s);
// [gains] and [gains.<controller>].
void ReadGainTables(const SchemaReader& r, const toml::table& root,
                    Scenario& s);
// [metrics]: method §6's time windows.
void ReadMetricWindows(const SchemaReader& r, const toml::table& root,
                       Scenario& s);

// The second pass's sections: they need s.plant and s.duration read.

// [plant] scale: turns s.plant into its scaled copy.
void ReadPlantScale(const SchemaReader& r, const toml::table& root,
                    Scenario& s);
// [disturbance] (method §4's enveloped table) or [[disturbance]] terms
// (method §9).
void ReadDisturbance(const SchemaReader& r, const toml::table& root,
                     Scenario& s);
// [sensor] and [actuator]: the per-axis values.
void ReadSignalModelAxes(const SchemaReader& r, const toml::table& root,
                         Scenario& s);
// [initial_model] over the plant's own Θ̂_0; its shorthand `scale = f`
// starts from Θ̂_0 = f Θ_true with `file_theta_true` the model file's truth
// (before [plant] scale's mismatch, which the controllers never see), and
// the parameter keys then override single entries.
void ReadInitialModel(const SchemaReader& r, const toml::table& root,
                      Scenario& s, const ParamVector& file_theta_true);

}  // namespace rfpt
