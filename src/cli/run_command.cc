// rfptbench run: one episode; prints the summary, writes summary.json and
// the trace (trace.csv, trace.h5 or none).
#include <cstdio>

#include "cli/commands.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "experiment/run_setup.h"
#include "io/atomic_file.h"
#include "io/report.h"
#include "io/trace.h"

namespace rfpt::cli {
namespace {

struct RunOptions {
  std::string controller;
  std::string scenario;
  double duration = 0;  // 0: the scenario's own
  std::string out;
  std::vector<std::string> sets;
  long max_cycles = kDefaultMaxCycles;
  SeedOptions seeds;
  std::string trace;
};

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub =
      app.add_subcommand("run", "Run one controller on one scenario");
  sub->add_option("-c,--controller", opt->controller,
                  "Controller name (see `rfptbench list`)")
      ->required();
  sub->add_option(
         "-s,--scenario", opt->scenario,
         "Scenario name (a file in scenarios/) or path to a .toml file")
      ->required();
  sub->add_option("--duration", opt->duration,
                  "Run only the first T seconds of the scenario")
      ->check(PositiveSeconds());
  sub->add_option("--out", opt->out,
                  "Output folder for summary.json and the trace "
                  "[default: results/runs/<scenario>/<controller>]");
  sub->add_option(
      "--set", opt->sets,
      "Override a scenario key, e.g. --set gains.lambda=12 (repeatable)");
  AddMaxCyclesOption(sub, opt->max_cycles);
  AddSeedOptions(sub, opt->seeds);
  AddTraceOption(sub, opt->trace);
  return {
      sub, [opt] {
        RunSetup setup;
        for (const std::string& s : opt->sets)
          setup.overrides.push_back(ParseOverride(s));
        setup.duration = opt->duration;
        setup.max_cycles = opt->max_cycles;
        setup.seeds = opt->seeds;
        setup.trace = TraceOption(opt->trace);
        ControllerNamed(opt->controller);  // fails early on an unknown name
        Scenario scenario = LoadRunScenario(opt->scenario, setup);
        const std::filesystem::path out =
            opt->out.empty() ? std::filesystem::path("results/runs") /
                                   scenario.name / opt->controller
                             : std::filesystem::path(opt->out);
        // Fail on a bad gain before any folder is made.
        scenario.GainsFor(opt->controller);
        EnsureWritableDirectory(out);
        const DirectoryLock lock(out);
        const EpisodeResult r = RunOne({opt->controller, &scenario, out});
        std::fputs(RunSummaryText(r, scenario.windows).c_str(), stdout);
        const std::string trace_file = TraceFileName(scenario.trace);
        std::printf("  wrote          %s%s%s\n", (out / "summary.json").c_str(),
                    trace_file.empty() ? "" : ", ",
                    trace_file.empty() ? "" : (out / trace_file).c_str());
        if (r.diverged_at) {
          std::fprintf(stderr, "rfptbench: run diverged at t = %.4f s (%s)\n",
                       *r.diverged_at, r.diverged_reason.c_str());
          return static_cast<int>(kDiverged);
        }
        return static_cast<int>(kOk);
      }};
}

}  // namespace rfpt::cli
