// rfptbench compare: every controller × scenario on a thread pool, one table.
#include <algorithm>
#include <cstdio>

#include "cli/commands.h"
#include "cli/progress.h"
#include "experiment/batch.h"
#include "experiment/parallel.h"
#include "experiment/run_setup.h"
#include "io/atomic_file.h"
#include "io/report.h"
#include "sim/stop.h"

namespace rfpt::cli {
namespace {

struct CompareOptions {
  std::string controllers = "all";
  std::string scenarios = "nominal,disturbed";
  double duration = 0;
  int jobs = DefaultJobs();
  std::string out = "results";
  std::vector<std::string> sets;
  long max_cycles = kDefaultMaxCycles;
  SeedOptions seeds;
  std::string gains;  // a tuned-gains file or a folder of them (tune --out)
  std::string trace;
};

int Compare(const CompareOptions& opt) {
  const std::vector<std::string> controllers =
      ParseControllerList(opt.controllers);
  RunSetup setup;
  for (const std::string& s : opt.sets)
    setup.overrides.push_back(ParseOverride(s));
  setup.duration = opt.duration;
  setup.max_cycles = opt.max_cycles;
  setup.seeds = opt.seeds;
  setup.trace = TraceOption(opt.trace);

  const TunedGains tuned =
      opt.gains.empty() ? TunedGains{} : LoadTunedGainsPath(opt.gains);
  const std::vector<Scenario> scenarios =
      LoadRunScenarios(SplitList(opt.scenarios, "scenario"), setup, tuned);
  const std::filesystem::path out(opt.out);
  EnsureWritableDirectory(out);
  const DirectoryLock lock(out);
  // The summaries describe the runs of one compare: an older one goes before
  // any run folder is replaced, so an interrupted compare leaves none that
  // describes other runs than the folders hold.
  for (const char* name : {"summary.json", "summary.csv", "summary.md"}) {
    std::error_code ec;
    std::filesystem::remove(out / name, ec);
  }

  std::vector<RunSpec> specs;
  BatchProgress progress;
  for (const std::string& c : controllers) {
    for (const Scenario& s : scenarios) {
      specs.push_back({c, &s, out / "runs" / s.name / c});
    }
  }
  std::vector<EpisodeResult> results;
  try {
    Progress bar("compare", progress);
    results = RunBatch(specs, opt.jobs, &progress,
                       [&](size_t, const EpisodeResult& r) { bar.RunDone(r); });
  } catch (const Interrupted& e) {
    const int done = progress.runs_done.load();
    throw Interrupted(e.signal(),
                      "kept the " + std::to_string(done) + " of " +
                          std::to_string(specs.size()) +
                          " runs that finished (each folder complete) under " +
                          (out / "runs").string() + "/, no summary");
  }
  // The files first, the table after: a closed stdout loses only the table.
  WriteFileAtomically(out / "summary.json",
                      CompareSummaryJson(results, scenarios));
  WriteFileAtomically(out / "summary.csv", CompareSummaryCsv(results));
  WriteFileAtomically(out / "summary.md",
                      CompareTable(results, true, scenarios));
  const std::string table = CompareTable(results, false, scenarios);
  std::fputs(table.c_str(), stdout);
  std::printf(
      "wrote %s/summary.{json,csv,md} and %zu run folders under %s/runs/\n",
      out.c_str(), results.size(), out.c_str());
  int diverged = 0;
  for (const EpisodeResult& r : results) {
    if (r.diverged_at) {
      ++diverged;
      std::fprintf(stderr, "rfptbench: %s on %s diverged at t = %.4f s (%s)\n",
                   r.controller.c_str(), r.scenario.c_str(), *r.diverged_at,
                   r.diverged_reason.c_str());
    }
  }
  return diverged > 0 ? kDiverged : kOk;
}

}  // namespace

Command AddCompareCommand(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Run every controller on every scenario and compare");
  sub->add_option("-c,--controllers", opt->controllers,
                  "\"all\" or a comma-separated list")
      ->capture_default_str();
  std::string robustness_set;
  for (const std::string& name : ScenarioSet("robustness"))
    robustness_set += (robustness_set.empty() ? "" : ", ") + name;
  sub->add_option("-s,--scenarios", opt->scenarios,
                  "Comma-separated scenario names or .toml paths; "
                  "\"robustness\" is method §9's set (" +
                      robustness_set + ")")
      ->capture_default_str();
  sub->add_option("--duration", opt->duration,
                  "Run only the first T seconds of each scenario")
      ->check(PositiveSeconds());
  sub->add_option("-j,--jobs", opt->jobs, "Episodes run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--out", opt->out, "Output folder")->capture_default_str();
  sub->add_option("--set", opt->sets,
                  "Override a key in every scenario (repeatable)");
  sub->add_option("--gains", opt->gains,
                  "Tuned gains over the scenarios' own: a file of "
                  "[gains.<controller>] tables or a folder of them (the --out "
                  "of `rfptbench tune`)");
  AddMaxCyclesOption(sub, opt->max_cycles);
  AddSeedOptions(sub, opt->seeds);
  AddTraceOption(sub, opt->trace);
  return {sub, [opt] { return Compare(*opt); }};
}

}  // namespace rfpt::cli
