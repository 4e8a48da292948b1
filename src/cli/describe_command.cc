// rfptbench describe: the one source of truth for names — plants (axes,
// parameters with units, true Θ, default Θ̂_0), controllers with their gains
// (unit, default, bounds, tuning interval), the metrics and each plant's trace
// columns — as text or as JSON for tools/*.py.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "control/registry.h"
#include "experiment/describe.h"
#include "experiment/load_scenario.h"
#include "io/data_dir.h"
#include "io/report.h"
#include "io/robustness_keys.h"
#include "plants/registry.h"
#include "util/format.h"

namespace rfpt::cli {
namespace {

// Each plant's name and the units of its axes (they share one unit per
// plant), for the robustness keys' {q} and {F}: gathered while the plants are
// loaded for their own section.
using PlantUnits = std::vector<std::pair<std::string, AxisInfo>>;

// `text` followed by spaces to `columns` characters (counting UTF-8 code
// points, so "f1 … fN" lines up too).
std::string Padded(const std::string& text, size_t columns) {
  size_t width = 0;
  for (const char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++width;
  }
  return text + std::string(width < columns ? columns - width : 0, ' ');
}

std::string DescribeText() {
  std::string out;
  PlantUnits plant_units;
  for (const PlantType& type : AllPlants()) {
    const auto plant = LoadPlant(DataDir() / "models" / type.model_file);
    plant_units.emplace_back(std::string(type.name), plant->axes()[0]);
    out += "plant " + std::string(type.name) + ": " +
           std::string(type.description) + " (method " +
           std::string(type.method) + ", models/" +
           std::string(type.model_file) +
           "), N = " + std::to_string(plant->dof()) +
           ", P = " + std::to_string(plant->num_params()) + "\n";
    out += "  parameter           unit       true    initial\n";
    const auto params = plant->parameters();
    for (size_t i = 0; i < params.size(); ++i) {
      const long k = static_cast<long>(i);
      char line[160];
      std::snprintf(line, sizeof(line), "  %-18s  %-8s %8s %10s\n",
                    params[i].key.c_str(), params[i].unit.c_str(),
                    Short(plant->theta_true()(k)).c_str(),
                    Short(plant->theta_initial()(k)).c_str());
      out += line;
    }
    std::string physical;
    for (const std::string& p : plant->PhysicalParameters())
      physical += (physical.empty() ? "" : ", ") + p;
    out += "  physical parameters ([plant] scale): " + physical + "\n";
  }
  // The shipped scenarios with their plant: the generic models' (method §13,
  // scenarios/<model>/) are where their plants show up, each at its N and P.
  out += "scenarios (-s NAME; plant, model, N, P):\n";
  for (const std::string& name : ShippedScenarioNames()) {
    std::string line = "  " + Padded(name, 28);
    try {
      const Scenario s = LoadScenarioFile(ResolveScenario(name));
      line += Padded(s.plant->type_name(), 12) + " models/" +
              s.plant->path().filename().string() +
              ", N = " + std::to_string(s.plant->dof()) +
              ", P = " + std::to_string(s.plant->num_params());
    } catch (const ScenarioError& e) {
      line += std::string("INVALID: ") + e.what();
    }
    out += line + "\n";
  }
  out += "gains (scenario [gains] or [gains.<controller>]):\n";
  out +=
      "  name            unit                          default   valid        "
      "tuned over\n";
  for (const GainSpec* spec : AllGainSpecs()) {
    const GainSpec& g = *spec;
    const std::string valid =
        std::string(g.min_exclusive ? "> " : "≥ ") + Short(g.min);
    const std::string tune = g.tunable ? "[" + Short(g.tune_min) + ", " +
                                             Short(g.tune_max) + "]" +
                                             (g.log_scale ? " log" : "")
                                       : "not tuned";
    char line[240];
    std::snprintf(line, sizeof(line), "  %-15s %-28s %9s   %-12s %s\n",
                  std::string(g.name).c_str(), std::string(g.unit).c_str(),
                  Short(g.default_value).c_str(),
                  std::isfinite(g.min) ? valid.c_str() : "any", tune.c_str());
    out += line;
  }
  out += "controllers and their gains:\n";
  for (const ControllerDefinition* c : AllControllers()) {
    std::string gains;
    for (const GainSpec& g : c->gains) {
      gains += (gains.empty() ? "" : ", ") + g.name;
    }
    out += "  " + c->name + ": " + gains +
           (c->builtin() ? "" : "  (plug-in: " + c->Origin() + ")") + "\n";
  }
  std::string metrics;
  for (const std::string& m : MetricNames()) {
    metrics += (metrics.empty() ? "" : ", ") + m;
  }
  out += "metrics: " + metrics + "\n";
  // The units per group of plants whose axes share them, e.g. "m | rad".
  std::vector<std::pair<std::string, AxisInfo>> groups;
  for (const auto& [plant, axis] : plant_units) {
    auto same = [&axis](const std::pair<std::string, AxisInfo>& g) {
      return g.second.unit == axis.unit &&
             g.second.force_unit == axis.force_unit;
    };
    const auto it = std::find_if(groups.begin(), groups.end(), same);
    if (it == groups.end()) {
      groups.emplace_back(plant, axis);
    } else {
      it->first += ", " + plant;
    }
  }
  std::string legend;
  for (const auto& g : groups)
    legend += (legend.empty() ? "" : " | ") + g.first;
  out += "robustness keys (method §9; all off unless given; units on " +
         legend + "):\n";
  for (const ScenarioKeyInfo& k : RobustnessKeys()) {
    std::vector<std::string> units;  // one per group, the same ones once
    for (const auto& g : groups) {
      const std::string u = UnitFor(k.unit, g.second);
      if (std::find(units.begin(), units.end(), u) == units.end()) {
        units.push_back(u);
      }
    }
    std::string unit;
    for (const std::string& u : units) unit += (unit.empty() ? "" : " | ") + u;
    out +=
        "  " +
        Padded("[" + std::string(k.section) + "] " + std::string(k.key), 36) +
        " " + Padded(unit, 13) + " " + std::string(k.meaning) + "\n";
  }
  return out;
}

}  // namespace

Command AddDescribeCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "describe",
      "Print the plants (parameters, units, true and initial Θ), the "
      "controllers' gains (defaults, bounds, tuning intervals), the metrics "
      "and "
      "the trace columns");
  sub->add_flag("--json", *json,
                "As JSON (what tools/*.py read instead of retyping names)");
  return {sub,
          [json] {
            std::fputs((*json ? DescribeJson() : DescribeText()).c_str(),
                       stdout);
            return static_cast<int>(kOk);
          },
          /*polls_for_stop=*/false};
}

}  // namespace rfpt::cli
