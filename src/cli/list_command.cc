// rfptbench list: the plants, controllers and shipped scenarios (each with
// its plant), one line each.
#include <cstdio>

#include "cli/commands.h"
#include "control/registry.h"
#include "experiment/load_scenario.h"
#include "io/data_dir.h"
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
        // Method §13's generic plant: the models shipped with scenarios.
        std::string generic;
        for (const std::string& model : ShippedScenarioFolders()) {
          generic += (generic.empty() ? "models/" : ", ") + model + ".xml";
        }
        std::printf(
            "  %-12s any tree of hinge and slide joints without the "
            "rfpt_plant tag (method §13; %s)\n",
            "rigid", generic.empty() ? "none shipped" : generic.c_str());
        std::printf("controllers:\n");
        for (const ControllerDefinition* c : AllControllers()) {
          std::printf(
              "  %-12s %s%s\n", c->name.c_str(), c->description.c_str(),
              c->builtin() ? "" : ("  [plug-in " + c->Origin() + "]").c_str());
        }
        // Each with its plant, and for the generic one its model (which the
        // name's folder also gives).
        std::printf("scenarios (%s):\n", (DataDir() / "scenarios").c_str());
        for (const std::string& name : ShippedScenarioNames()) {
          std::string what, plant;
          try {
            const Scenario s = LoadScenarioFile(ResolveScenario(name));
            what = s.description;
            plant = s.plant->type_name();
            if (plant == "rigid")
              plant += " (" + s.plant->path().filename().string() + ")";
          } catch (const ScenarioError& e) {
            what = std::string("INVALID: ") + e.what();
          }
          std::printf("  %-27s %-30s %s\n", name.c_str(), plant.c_str(),
                      what.c_str());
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
