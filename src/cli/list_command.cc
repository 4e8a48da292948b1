// rfptbench list: the controllers and the shipped scenarios, one line each.
#include <cstdio>

#include "cli/commands.h"
#include "control/registry.h"
#include "sim/scenario_file.h"

namespace rfpt::cli {

Command AddListCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "list", "List the controllers and the shipped scenarios");
  return {sub, [] {
            std::printf("controllers:\n");
            for (const ControllerInfo& c : AllControllers()) {
              std::printf("  %-12s %.*s\n", std::string(c.name).c_str(),
                          static_cast<int>(c.description.size()),
                          c.description.data());
            }
            std::printf("scenarios (%s):\n", (DataDir() / "scenarios").c_str());
            for (const std::string& name : ShippedScenarioNames()) {
              std::string what;
              try {
                what = LoadScenarioFile(ResolveScenario(name)).description;
              } catch (const ScenarioError& e) {
                what = std::string("INVALID: ") + e.what();
              }
              std::printf("  %-12s %s\n", name.c_str(), what.c_str());
            }
            return static_cast<int>(kOk);
          }};
}

}  // namespace rfpt::cli
