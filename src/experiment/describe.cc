// The describe document as JSON.
#include "experiment/describe.h"

#include <cmath>
#include <utility>
#include <vector>

#include "control/registry.h"
#include "experiment/load_scenario.h"
#include "io/data_dir.h"
#include "io/json.h"
#include "io/metadata.h"
#include "io/report.h"
#include "io/robustness_keys.h"
#include "plants/registry.h"

namespace rfpt {
namespace {

void Bound(JsonWriter& w, const char* key, double v) {
  w.Key(key);
  if (std::isfinite(v)) {
    w.Value(v);
  } else {
    w.Null();
  }
}

// Each plant's name and the units of its axes (they share one unit per
// plant), for the robustness keys' {q} and {F}: gathered while the plants are
// loaded for their own section.
using PlantUnits = std::vector<std::pair<std::string, AxisInfo>>;

}  // namespace

std::string DescribeJson() {
  JsonWriter w;
  w.BeginObject();
  w.Key("plants").BeginArray();
  PlantUnits plant_units;
  for (const PlantType& type : AllPlants()) {
    const auto plant = LoadPlant(DataDir() / "models" / type.model_file);
    plant_units.emplace_back(std::string(type.name), plant->axes()[0]);
    w.BeginObject();
    WritePlantFields(w, *plant);
    w.Key("description").Value(type.description);
    w.Key("method").Value(type.method);
    w.Key("scenario_prefix").Value(type.scenario_prefix);
    w.EndObject();
  }
  w.EndArray();
  w.Key("controllers").BeginArray();
  for (const ControllerDefinition* c : AllControllers()) {
    w.BeginObject();
    w.Key("name").Value(c->name);
    w.Key("description").Value(c->description);
    w.Key("origin").Value(c->Origin());
    w.Key("gains").BeginArray();
    for (const GainSpec& g : c->gains) w.Value(g.name);
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.Key("gains").BeginArray();
  for (const GainSpec* spec : AllGainSpecs()) {
    const GainSpec& g = *spec;
    w.BeginObject();
    w.Key("name").Value(g.name);
    w.Key("unit").Value(g.unit);
    w.Key("meaning").Value(g.meaning);
    w.Key("default").Value(g.default_value);
    Bound(w, "min", g.min);
    w.Key("min_exclusive").Value(g.min_exclusive);
    Bound(w, "max", g.max);
    w.Key("tunable").Value(g.tunable);
    if (g.tunable) {
      w.Key("tune_min").Value(g.tune_min);
      w.Key("tune_max").Value(g.tune_max);
      w.Key("log_scale").Value(g.log_scale);
    }
    w.EndObject();
  }
  w.EndArray();
  w.Key("metrics").BeginArray();
  for (const std::string& m : MetricNames()) w.Value(m);
  w.EndArray();
  w.Key("scenario_keys").BeginArray();  // method §9's tables
  for (const ScenarioKeyInfo& k : RobustnessKeys()) {
    w.BeginObject();
    w.Key("section").Value(k.section);
    w.Key("key").Value(k.key);
    w.Key("unit").Value(k.unit);  // {q}, {F}: the plant's axis units
    w.Key("unit_by_plant").BeginObject();
    for (const auto& [plant, axis] : plant_units) {
      w.Key(plant).Value(UnitFor(k.unit, axis));
    }
    w.EndObject();
    w.Key("meaning").Value(k.meaning);
    w.EndObject();
  }
  w.EndArray();
  w.Key("scenarios").BeginArray();
  for (const std::string& name : ShippedScenarioNames()) {
    WriteScenarioJson(w, LoadScenarioFile(ResolveScenario(name)));
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

}  // namespace rfpt
