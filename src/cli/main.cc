// rfptbench: the command-line front of the suite.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "control/controller.h"
#include "io/atomic_file.h"
#include "io/scenario_file.h"
#include "plant/mujoco_errors.h"
#include "plant/mujoco_util.h"
#include "plugin/plugin_library.h"
#include "sim/stop.h"
#include "sweep/input_errors.h"
#include "sweep/store.h"
#if RFPT_WITH_RENDER
#include "render/render_error.h"
#endif

namespace {

// The library's bad-input errors and the renderer's.
bool IsBadInput(const std::exception& e) {
#if RFPT_WITH_RENDER
  if (dynamic_cast<const rfpt::render::RenderError*>(&e) != nullptr)
    return true;
#endif
  return rfpt::IsBadInput(e);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rfpt::cli;
  rfpt::InstallMujocoErrorHandlers();
  rfpt::InstallStopHandlers();
  // A closed pipe (`rfptbench compare | head`) must not kill the process
  // before its files are written; writes to stdout then just fail.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{
      "rfptbench: RFPT-based adaptivity and the modified AIDCR against "
      "baselines on\n"
      "plants simulated by MuJoCo (see `rfptbench list`; docs/method.md). "
      "Data folder (models/, scenarios/, sweeps/): $RFPTBENCH_DATA_DIR, else "
      "bin/../share/rfptbench when installed, else the source tree; here:\n" +
      rfpt::DataDir().string()};
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      AddListCommand(app),       AddRunCommand(app),
      AddCompareCommand(app),    AddValidateCommand(app),
      AddRenderCommand(app),     AddPlantCheckCommand(app),
      AddDescribeCommand(app),   AddSweepCommand(app),
      AddSweepMergeCommand(app), AddSweepReportCommand(app),
      AddTuneCommand(app),       AddLeaderboardCommand(app)};
  // Plug-in controllers (method §12): --plugin before the subcommand or on
  // any subcommand that names controllers, and $RFPTBENCH_PLUGINS.
  const std::string plugin_help =
      "Load the controllers of a plug-in library (method §12; repeatable; "
      "$RFPTBENCH_PLUGINS adds a ':'-separated list)";
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins, plugin_help)->type_name("FILE");
  std::vector<std::vector<std::string>> sub_plugins(commands.size());
  for (size_t i = 0; i < commands.size(); ++i) {
    static const std::set<std::string> kTakesControllers = {
        "list",   "run",      "compare", "validate",
        "render", "describe", "sweep",   "tune"};
    if (kTakesControllers.count(commands[i].app->get_name()) != 0) {
      commands[i]
          .app->add_option("--plugin", sub_plugins[i], plugin_help)
          ->type_name("FILE");
    }
  }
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
    for (const std::filesystem::path& file : rfpt::PluginsFromEnvironment())
      rfpt::LoadPlugin(file);
    for (const std::string& file : plugins) rfpt::LoadPlugin(file);
    for (size_t i = 0; i < commands.size(); ++i) {
      if (!commands[i].app->parsed()) continue;
      for (const std::string& file : sub_plugins[i]) rfpt::LoadPlugin(file);
    }
    for (const Command& c : commands) {
      if (!c.app->parsed()) continue;
      if (!c.polls_for_stop) return c.run();
      const rfpt::StopPolling polling;
      const int status = c.run();
      // A signal that came after the last poll still ends the command as
      // interrupted: scripts must be able to trust 128 + signal.
      if (const int s = rfpt::StopSignal(); s != 0) throw rfpt::Interrupted(s);
      return status;
    }
  } catch (const rfpt::Interrupted& e) {
    std::fprintf(stderr, "rfptbench: %s; temporary files removed%s%s\n",
                 e.what(), e.kept().empty() ? "" : "; ", e.kept().c_str());
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rfptbench: %s: %s\n",
                 IsBadInput(e) ? "error" : "internal error", e.what());
    return IsBadInput(e) ? kBadInput : kFailed;
  }
  return kOk;
}
