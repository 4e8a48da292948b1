// rfptbench tune (method §11): the options of a tuning and what it prints;
// the experiment itself (search, held-out runs, store, reports) is
// src/tune/'s.
#include <algorithm>
#include <cstdio>
#include <optional>

#include "cli/commands.h"
#include "experiment/hash.h"
#include "experiment/load_scenario.h"
#include "experiment/parallel.h"
#include "io/atomic_file.h"
#include "io/json.h"
#include "sweep/store.h"
#include "tune/tune_report.h"
#include "tune/tuning.h"
#include "util/format.h"

namespace rfpt::cli {
namespace {

struct TuneOptions {
  std::string controllers = "all";
  std::string train = "disturbed";
  std::string evaluate = "shipped";
  int budget = 60;
  int replicates = 3;
  int held_out = 3;
  double duration = 0;
  long long seed = 0;
  int jobs = DefaultJobs();
  std::string out = "results/tuned";
  long max_cycles = kDefaultMaxCycles;
};

std::string CommandLine(const TuneOptions& opt) {
  std::string c = "rfptbench tune -c " + opt.controllers + " -s " + opt.train +
                  " --budget " + std::to_string(opt.budget) + " --replicates " +
                  std::to_string(opt.replicates) + " --held-out " +
                  std::to_string(opt.held_out) + " --seed " +
                  std::to_string(opt.seed);
  if (opt.duration > 0) c += " --duration " + Short(opt.duration);
  return c;
}

// The plan's scenarios: each by its file (a name resolves to the shipped
// one, a path is that file), the same file twice refused.
TuningPlan PlanOf(const TuneOptions& opt) {
  TuningPlan plan;
  plan.controllers = ParseControllerList(opt.controllers);
  plan.budget = opt.budget;
  plan.replicates = opt.replicates;
  plan.held_out = opt.held_out;
  plan.seed = static_cast<uint64_t>(opt.seed);
  plan.jobs = opt.jobs;
  plan.command = CommandLine(opt);
  auto load = [&opt](const std::filesystem::path& file) {
    Scenario s = LoadScenarioFile(file);
    ApplyDuration(s, opt.duration, opt.max_cycles);
    return s;
  };
  std::vector<std::filesystem::path> seen;
  auto first_time = [&seen](const std::filesystem::path& file) {
    const std::filesystem::path key = std::filesystem::weakly_canonical(file);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) return false;
    seen.push_back(key);
    return true;
  };
  for (const std::string& name : SplitList(opt.train, "scenario")) {
    const std::filesystem::path file = ResolveScenario(name);
    if (!first_time(file)) {
      throw std::invalid_argument("-s: scenario \"" + name +
                                  "\" is given twice (" + file.string() + ")");
    }
    plan.train.push_back(load(file));
  }
  const std::string plant = plan.train.front().plant->type_name();
  for (const Scenario& s : plan.train) {
    if (s.plant->type_name() != plant) {
      throw std::invalid_argument("the training scenarios are for plants " +
                                  plant + " and " + s.plant->type_name() +
                                  "; tune one plant at a time");
    }
  }
  // The report's scenarios: the training ones (held-out replicates), then
  // every other shipped scenario of the plant, or the listed ones.
  plan.evaluate = plan.train;
  std::vector<std::string> names;
  if (opt.evaluate == "shipped") {
    names = ShippedScenarioNames();
  } else if (opt.evaluate != "none") {
    names = SplitList(opt.evaluate, "scenario");
  }
  for (const std::string& n : names) {
    const std::filesystem::path file = ResolveScenario(n);
    if (!first_time(file)) continue;  // trained on, or listed twice
    Scenario s = load(file);
    if (s.plant->type_name() != plant) {
      // The shipped set spans every plant; a listed scenario must fit.
      if (opt.evaluate == "shipped") continue;
      throw std::invalid_argument("--evaluate: scenario \"" + n +
                                  "\" is for plant " + s.plant->type_name() +
                                  ", the training scenarios for " + plant +
                                  "; tune one plant at a time");
    }
    plan.evaluate.push_back(std::move(s));
  }
  return plan;
}

int TuneAll(const TuneOptions& opt) {
  if (opt.budget < 1) {
    throw std::invalid_argument("--budget must be at least 1, got " +
                                std::to_string(opt.budget));
  }
  const TuningPlan plan = PlanOf(opt);
  const std::filesystem::path out(opt.out);
  EnsureWritableDirectory(out);
  const DirectoryLock lock(out);
  // The store belongs to these options: another tuning into the same folder
  // is refused. The scenario files are in every run's id, so an edited file
  // runs again under the same options.
  StoreHeader header;
  header.name = "tune";
  header.hash = Fnv128()
                    .Add("rfptbench tune v2")
                    .Add(plan.command)
                    .Add(opt.evaluate)
                    .Hex();
  {
    JsonWriter spec;
    spec.BeginObject().Key("command").Value(plan.command).EndObject();
    header.spec_json = spec.str();
  }
  header.sweep_file = plan.command;
  header.tool_version = RFPT_VERSION;
  header.axis_keys = {"scenario", "gains"};
  std::optional<SweepStore> store;
  try {
    store.emplace(out / "tune.sqlite", header);
  } catch (const StoreError& e) {
    if (std::string(e.what()).find("with other runs") == std::string::npos)
      throw;
    throw StoreError((out / "tune.sqlite").string() +
                     ": holds the runs of another tuning (other options); "
                     "give another --out, or delete the file to start over");
  }
  TuningRuns runs(*store);
  if (runs.stored_at_start() > 0) {
    std::printf("tune: resuming: %ld runs already in %s\n",
                runs.stored_at_start(), (out / "tune.sqlite").c_str());
  }
  const size_t runs_per_evaluation =
      plan.train.size() * static_cast<size_t>(plan.replicates);
  const std::vector<ControllerReport> reports = RunTuning(
      plan, runs,
      [&](const ControllerReport& r) {
        std::printf(
            "tune: %-12s %d evaluations x %zu runs: objective %s -> %s "
            "(%.1f s)\n",
            r.controller.c_str(), plan.budget, runs_per_evaluation,
            Sci3(r.train_default).c_str(), Sci3(r.train_tuned).c_str(),
            r.seconds);
        WriteFileAtomically(out / (r.controller + ".toml"), GainsToml(r, plan));
      },
      [](const std::string& name) {
        std::printf("tune: %s has no tunable gain, skipped\n", name.c_str());
      });
  WriteFileAtomically(out / "report.json", TuningReportJson(reports, plan));
  WriteFileAtomically(out / "report.md", TuningReportMarkdown(reports, plan));
  std::printf(
      "wrote %zu gain files, report.json and report.md to %s (%ld runs read "
      "back from tune.sqlite)\n",
      reports.size(), out.c_str(), runs.reused());
  return kOk;
}

}  // namespace

Command AddTuneCommand(CLI::App& app) {
  auto opt = std::make_shared<TuneOptions>();
  CLI::App* sub = app.add_subcommand(
      "tune",
      "Tune every controller's gains with the same budget (method §11): "
      "NLopt's "
      "CRS2 on training replicates, then default vs tuned on held-out ones");
  sub->add_option("-c,--controllers", opt->controllers,
                  "\"all\" or a comma-separated list")
      ->capture_default_str();
  sub->add_option("-s,--scenarios", opt->train,
                  "Training scenarios (one plant), comma-separated")
      ->capture_default_str();
  sub->add_option("--budget", opt->budget,
                  "Objective evaluations per controller, exactly")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option(
         "--replicates", opt->replicates,
         "Training replicates per scenario in one evaluation (0 … K-1)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--held-out", opt->held_out,
                  "Held-out replicates per scenario in the report (1000 …)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--evaluate", opt->evaluate,
                  "Scenarios of the report besides the training ones: "
                  "\"shipped\" (every shipped one of the plant), \"none\" or a "
                  "list")
      ->capture_default_str();
  sub->add_option("--duration", opt->duration,
                  "Run only the first T seconds of each scenario")
      ->check(PositiveSeconds());
  sub->add_option("--seed", opt->seed, "The search's seed")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("-j,--jobs", opt->jobs, "Episodes run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--out", opt->out, "Output folder")->capture_default_str();
  AddMaxCyclesOption(sub, opt->max_cycles);
  return {sub, [opt] { return TuneAll(*opt); }};
}

}  // namespace rfpt::cli
