// rfptbench list: the controllers and the shipped scenarios, one line each.
#include <cstdio>

#include "cli/commands.h"
#include "control/registry.h"
#include "experiment/load_scenario.h"
#include "plants/registry.h"
#include "sweep/sweep.h"

namespace rfpt::cli {

Command AddListCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "list", "List the plants, controllers and shipped scenarios");
  return {
      sub,
      [] {
        std::printf("plants:\n");
        for (const PlantType& p : AllPlants()) {
          std::printf("  %-12s %.*s (method %.*s; models/%.*s)\n",
                      std::string(p.name).c_str(),
                      static_cast<int>(p.description.size()),
                      p.description.data(), static_cast<int>(p.method.size()),
                      p.method.data(), static_cast<int>(p.model_file.size()),
                      p.model_file.data());
        }
        std::printf("controllers:\n");
        for (const ControllerDefinition* c : AllControllers()) {
          std::printf(
              "  %-12s %s%s\n", c->name.c_str(), c->description.c_str(),
              c->builtin() ? "" : ("  [plug-in " + c->Origin() + "]").c_str());
        }
        std::printf("scenarios (%s):\n", (DataDir() / "scenarios").c_str());
        for (const std::string& name : ShippedScenarioNames()) {
          std::string what;
          try {
            what = LoadScenarioFile(ResolveScenario(name)).description;
          } catch (const ScenarioError& e) {
            what = std::string("INVALID: ") + e.what();
          }
          std::printf("  %-17s %s\n", name.c_str(), what.c_str());
        }
        std::printf("sweeps (%s):\n", (DataDir() / "sweeps").c_str());
        for (const std::string& name : ShippedSweepNames()) {
          std::string what;
          try {
            what = LoadSweepFile(ResolveSweepFile(name)).description;
          } catch (const ScenarioError& e) {
            what = std::string("INVALID: ") + e.what();
          }
          std::printf("  %-17s %s\n", name.c_str(), what.c_str());
        }
        return static_cast<int>(kOk);
      },
      /*polls_for_stop=*/false};
}

}  // namespace rfpt::cli
