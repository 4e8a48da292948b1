// rfptbench: the command-line front of the suite.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "plant/mujoco_plant.h"
#include "sim/atomic_file.h"
#include "sim/mujoco_errors.h"
#include "sim/scenario_file.h"

int main(int argc, char** argv) {
  using namespace rfpt::cli;
  rfpt::InstallMujocoErrorHandlers();
  CLI::App app{
      "rfptbench: RFPT-based adaptivity and the modified AIDCR on two coupled "
      "van der Pol\n"
      "oscillators, simulated by MuJoCo. Data folder (models/, scenarios/): "
      "$RFPTBENCH_DATA_DIR,\n"
      "else " RFPT_DEFAULT_DATA_DIR "."};
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      AddListCommand(app), AddRunCommand(app), AddCompareCommand(app),
      AddValidateCommand(app), AddPlantCheckCommand(app)};
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const Command& c : commands) {
      found = found || c.app->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!found) {
      std::fprintf(stderr,
                   "rfptbench: error: unknown subcommand \"%s\" (known: %s)\n",
                   argv[1], known.c_str());
      return kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other input error.
    std::fprintf(stderr, "rfptbench: error: %s (see --help)\n", e.what());
    return kBadInput;
  }
  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const rfpt::ModelError& e) {
    std::fprintf(stderr, "rfptbench: error: %s\n", e.what());
    return kBadInput;
  } catch (const rfpt::ScenarioError& e) {
    std::fprintf(stderr, "rfptbench: error: %s\n", e.what());
    return kBadInput;
  } catch (const rfpt::OutputError& e) {
    std::fprintf(stderr, "rfptbench: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rfptbench: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rfptbench: internal error: %s\n", e.what());
    return kFailed;
  }
  return kOk;
}
