// The names a reader of results needs (units, symbols, columns), from the code
// that defines them.
#include "io/metadata.h"

#include "control/registry.h"
#include "io/trace.h"

namespace rfpt {

namespace {

void WriteScale(JsonWriter& w, const ParameterScale& scale) {
  w.Key("scale").BeginObject();
  for (const auto& [name, factor] : scale) w.Key(name).Value(factor);
  w.EndObject();
}

}  // namespace

void WritePlantFields(JsonWriter& w, const PlantModel& plant) {
  w.Key("name").Value(plant.type_name());
  w.Key("model").Value(plant.path().string());
  w.Key("timestep_s").Value(plant.timestep());
  w.Key("axes").BeginArray();
  for (const AxisInfo& a : plant.axes()) {
    w.BeginObject();
    w.Key("name").Value(a.name);
    w.Key("unit").Value(a.unit);
    w.Key("force_unit").Value(a.force_unit);
    w.EndObject();
  }
  w.EndArray();
  w.Key("parameters").BeginArray();
  const auto params = plant.parameters();
  for (size_t i = 0; i < params.size(); ++i) {
    const long k = static_cast<long>(i);
    w.BeginObject();
    w.Key("key").Value(params[i].key);
    w.Key("symbol").Value(params[i].symbol);
    w.Key("unit").Value(params[i].unit);
    w.Key("true").Value(plant.theta_true()(k));
    w.Key("initial").Value(plant.theta_initial()(k));
    w.EndObject();
  }
  w.EndArray();
  w.Key("theta_true").NumberArray(AsSpan(plant.theta_true()));
  w.Key("theta_initial").NumberArray(AsSpan(plant.theta_initial()));
  w.Key("initial_theta_err")
      .Value((plant.theta_initial() - plant.theta_true()).norm());
  w.Key("physical_parameters").BeginArray();
  for (const std::string& p : plant.PhysicalParameters()) w.Value(p);
  w.EndArray();
  WriteScale(w, plant.scale());
  w.Key("trace_columns").BeginArray();
  for (const std::string& c : TraceColumns(plant)) w.Value(c);
  w.EndArray();
  // The same columns by quantity: a generic plant's (method §13) depend on its
  // model file, so a results folder names them itself.
  w.Key("trace_column_groups").BeginObject();
  for (const TraceColumnGroup& g : TraceColumnGroups(plant)) {
    w.Key(g.name).BeginArray();
    for (const std::string& c : g.columns) w.Value(c);
    w.EndArray();
  }
  w.EndObject();
}

void WriteScenarioJson(JsonWriter& w, const Scenario& s) {
  w.BeginObject();
  w.Key("name").Value(s.name);
  w.Key("plant").Value(s.plant->type_name());
  w.Key("model").Value(s.plant->path().string());
  w.Key("description").Value(s.description);
  w.Key("duration_s").Value(s.duration);
  // Method §9's mismatch: the truth of this scenario, which a scaled plant
  // makes differ from the plant entry's.
  WriteScale(w, s.plant->scale());
  w.Key("theta_true").NumberArray(AsSpan(s.plant->theta_true()));
  w.Key("initial_model_error").Value(s.initial_model_error);
  w.Key("disturbance").BeginObject();
  w.Key("enabled").Value(s.disturbance.enabled);
  w.Key("start_s").Value(s.disturbance.start);
  w.Key("end_s").Value(s.disturbance.end);
  w.EndObject();
  w.Key("windows").BeginObject();
  w.Key("early_end_s").Value(s.windows.early_end);
  w.Key("late_fraction").Value(s.windows.late_fraction);
  w.Key("def_late_span_s").Value(s.windows.def_late_span);
  w.Key("window_start_s").Value(s.windows.window_start);
  w.Key("window_end_s").Value(s.windows.window_end);
  w.EndObject();
  w.EndObject();
}

void WriteControllerNames(JsonWriter& w) {
  w.BeginArray();
  for (const ControllerDefinition* c : AllControllers()) w.Value(c->name);
  w.EndArray();
}

}  // namespace rfpt
