// Loading a scenario file: its top-level keys read in order, the model's plant
// bound, and each section handed to its reader (io/scenario_sections.h).
#include "io/scenario_file.h"

#include <limits>
#include <set>
#include <string>

#include "io/plant_cache.h"
#include "io/scenario_sections.h"
#include "io/schema_reader.h"
#include "io/toml_parse.h"
#include "util/format.h"

namespace rfpt {

Scenario LoadScenarioFile(const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides) {
  return ParseScenarioText(ReadTextFile(file, "scenario"), file, overrides);
}

Scenario ParseScenarioText(std::string_view text,
                           const std::filesystem::path& file,
                           const std::vector<ScenarioOverride>& overrides) {
  toml::table root = ParseWithOverrides(text, file, overrides);
  std::set<std::string> overridden;
  for (const ScenarioOverride& o : overrides) overridden.insert(o.key);
  const SchemaReader r(file, overridden);
  r.OnlyKeys(root, "",
             {"description", "model", "duration", "trace_every", "seed",
              "nominal", "disturbance", "sensor", "actuator", "plant",
              "initial_model", "gains", "metrics"});

  Scenario s;
  s.name = file.stem().string();
  s.source = file;
  s.description = r.String(root, "description", "");
  const std::string model = r.String(root, "model", "");
  if (model.empty())
    r.Fail(&root, "model", "missing (the MJCF plant, relative to this file)");
  if (model.find('\0') != std::string::npos)
    r.Fail(root.get("model"), "model", "contains a NUL character");
  std::filesystem::path model_path = std::filesystem::path(model).is_absolute()
                                         ? std::filesystem::path(model)
                                         : file.parent_path() / model;
  model_path = model_path.lexically_normal();
  try {
    s.plant = LoadPlantShared(model_path);
  } catch (const ModelError& e) {
    r.Fail(root.get("model"), "model", e.what());
  }
  ReadPlantMismatch(r, root, s);
  const PlantModel& plant = *s.plant;
  const int n_axes = plant.dof();

  s.duration = r.RequiredNumber(root, "", "duration");
  if (s.duration <= 0)
    r.Fail(root.get("duration"), "duration", "must be positive");
  if (!(s.cycle_count() >= 1)) {  // an upper bound is the command's to set
    r.Fail(root.get("duration"), "duration",
           "shorter than one control cycle (h = " + Short(plant.timestep()) +
               " s)");
  }
  if (const toml::node* n = root.get("trace_every")) {
    if (!n->is_integer() || n->value<int64_t>().value() < 1 ||
        n->value<int64_t>().value() > 1000000) {
      r.Fail(n, "trace_every", "expected a whole number of cycles ≥ 1");
    }
    s.trace_every = static_cast<int>(n->value<int64_t>().value());
  }

  std::vector<std::string> axis_keys;
  for (int i = 0; i < n_axes; ++i) axis_keys.push_back(plant.axes()[i].name);
  const toml::table* nominal = r.Table(root, "", "nominal");
  if (nominal == nullptr)
    r.Fail(&root, "nominal", "missing (the nominal trajectory of every axis)");
  r.OnlyKeys(*nominal, "nominal", axis_keys,
             "unknown key for plant " + plant.type_name());
  s.nominal.axis.resize(n_axes);
  for (int i = 0; i < n_axes; ++i) {
    const std::string& key = axis_keys[i];
    if (!nominal->contains(key)) r.Fail(nominal, "nominal." + key, "missing");
    s.nominal.axis[i] = ReadSines(r, *nominal, "nominal", key);
  }

  s.disturbance.force.resize(n_axes);
  s.seed = static_cast<uint64_t>(
      r.IntegerOr(root, "", "seed", 0, 0, std::numeric_limits<int64_t>::max()));
  ReadDisturbance(r, root, s);
  ReadSensorAndActuator(r, root, s);
  ReadInitialModel(r, root, s);
  ReadGainTables(r, root, s);
  ReadMetricWindows(r, root, s);
  return s;
}

}  // namespace rfpt
