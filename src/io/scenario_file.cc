// Reading a scenario file in two passes: its top-level keys read in order and
// the plant-independent sections checked (ReadScenarioText), then the plant
// bound and the sections it decides read (BindPlant); each section is handed
// to its reader (io/scenario_sections.h).
#include "io/scenario_file.h"

#include <limits>
#include <set>
#include <string>

#include "io/scenario_sections.h"
#include "io/schema_reader.h"
#include "io/toml_parse.h"
#include "util/format.h"

namespace rfpt {

struct ParsedScenario::Source {
  toml::table root;  // with its source positions, for the second pass
  std::set<std::string> overridden;
};

void ParsedScenario::FailModel(const std::string& problem) const {
  const SchemaReader r(file(), source_->overridden);
  r.Fail(source_->root.get("model"), "model", problem);
}

ParsedScenario ReadScenarioFile(
    const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides) {
  return ReadScenarioText(ReadTextFile(file, "scenario"), file, overrides);
}

ParsedScenario ReadScenarioText(
    std::string_view text, const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides) {
  auto source = std::make_shared<ParsedScenario::Source>();
  source->root = ParseWithOverrides(text, file, overrides);
  for (const ScenarioOverride& o : overrides) source->overridden.insert(o.key);
  const toml::table& root = source->root;
  const SchemaReader r(file, source->overridden);
  r.OnlyKeys(root, "",
             {"description", "model", "duration", "trace_every", "trace",
              "seed", "nominal", "disturbance", "sensor", "actuator", "plant",
              "initial_model", "gains", "metrics"});

  Scenario s;
  s.name = ScenarioNameOf(file);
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
  ReadPlantSettings(r, root, s);

  s.duration = r.RequiredNumber(root, "", "duration");
  if (s.duration <= 0)
    r.Fail(root.get("duration"), "duration", "must be positive");
  if (const toml::node* n = root.get("trace_every")) {
    if (!n->is_integer() || n->value<int64_t>().value() < 1 ||
        n->value<int64_t>().value() > 1000000) {
      r.Fail(n, "trace_every", "expected a whole number of cycles ≥ 1");
    }
    s.trace_every = static_cast<int>(n->value<int64_t>().value());
  }
  if (const toml::node* n = root.get("trace")) {
    const std::optional<TraceFormat> f =
        n->is_string() ? TraceFormatNamed(n->value<std::string>().value())
                       : std::nullopt;
    if (!f) r.Fail(n, "trace", "expected \"csv\", \"hdf5\" or \"none\"");
    s.trace = *f;
  }
  if (r.Table(root, "", "nominal") == nullptr)
    r.Fail(&root, "nominal", "missing (the nominal trajectory of every axis)");
  s.seed = static_cast<uint64_t>(
      r.IntegerOr(root, "", "seed", 0, 0, std::numeric_limits<int64_t>::max()));
  ReadSignalModelSettings(r, root, s);
  ReadGainTables(r, root, s);
  ReadMetricWindows(r, root, s);
  return ParsedScenario(std::move(source), std::move(s), std::move(model_path));
}

Scenario BindPlant(const ParsedScenario& parsed,
                   std::shared_ptr<const PlantModel> plant) {
  const toml::table& root = parsed.source().root;
  const SchemaReader r(parsed.file(), parsed.source().overridden);
  Scenario s = parsed.values();
  s.plant = std::move(plant);
  const ParamVector file_theta_true = s.plant->theta_true();
  ReadPlantScale(r, root, s);
  const PlantModel& p = *s.plant;
  const int n_axes = p.dof();
  if (!(s.cycle_count() >= 1)) {  // an upper bound is the command's to set
    r.Fail(
        root.get("duration"), "duration",
        "shorter than one control cycle (h = " + Short(p.timestep()) + " s)");
  }

  std::vector<std::string> axis_keys;
  for (int i = 0; i < n_axes; ++i) axis_keys.push_back(p.axes()[i].name);
  const toml::table* nominal = r.Table(root, "", "nominal");
  r.OnlyKeys(*nominal, "nominal", axis_keys,
             "unknown key for plant " + p.type_name());
  s.nominal.axis.resize(n_axes);
  for (int i = 0; i < n_axes; ++i) {
    const std::string& key = axis_keys[i];
    if (!nominal->contains(key)) r.Fail(nominal, "nominal." + key, "missing");
    s.nominal.axis[i] = ReadSines(r, *nominal, "nominal", key);
  }

  s.disturbance.force.resize(n_axes);
  ReadDisturbance(r, root, s);
  ReadSignalModelAxes(r, root, s);
  ReadInitialModel(r, root, s, file_theta_true);
  return s;
}

}  // namespace rfpt
