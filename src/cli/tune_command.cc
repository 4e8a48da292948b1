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
#include "tune/pareto.h"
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
  std::string objective;  // empty: rms_e, or lqr with --pareto
  std::optional<double> rho;
  std::string pareto;  // a ρ list: tune once per ρ under lqr
};

std::string CommandLine(const TuneOptions& opt) {
  std::string c = "rfptbench tune -c " + opt.controllers + " -s " + opt.train +
                  " --budget " + std::to_string(opt.budget) + " --replicates " +
                  std::to_string(opt.replicates) + " --held-out " +
                  std::to_string(opt.held_out) + " --seed " +
                  std::to_string(opt.seed);
  if (opt.duration > 0) c += " --duration " + Short(opt.duration);
  // (rms_e alone adds nothing: the stores of earlier tunings still resume.)
  if (!opt.pareto.empty()) {
    c += " --pareto " + opt.pareto;
  } else if (opt.objective == "lqr") {
    c += " --objective lqr";
    if (opt.rho) c += " --rho " + FloatToml(*opt.rho);
  }
  return c;
}

// The objective the options ask for; --rho and --pareto only with lqr.
Objective ObjectiveOf(const TuneOptions& opt) {
  const std::string name = opt.objective.empty()
                               ? (opt.pareto.empty() ? "rms_e" : "lqr")
                               : opt.objective;
  if (name != "rms_e" && name != "lqr") Objective::Named(name, 0);  // refused
  if (!opt.pareto.empty()) {
    if (name != "lqr") {
      throw std::invalid_argument(
          "--pareto tunes under --objective lqr (rho weighs effort against "
          "tracking), not " +
          name);
    }
    if (opt.rho) {
      throw std::invalid_argument(
          "--pareto tunes once per rho of its list; give --rho or --pareto, "
          "not both");
    }
    return Objective::Named("lqr", ParseRhoList(opt.pareto).front());
  }
  if (name == "lqr" && !opt.rho) {
    throw std::invalid_argument(
        "--objective lqr needs --rho R (m²/N², the weight of effort)");
  }
  if (name == "rms_e" && opt.rho) {
    throw std::invalid_argument(
        "--rho is the lqr objective's weight; give --objective lqr with it");
  }
  return Objective::Named(name, opt.rho.value_or(0));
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
  plan.objective = ObjectiveOf(opt);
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
  std::vector<std::string> train_names;
  for (const std::string& name : SplitList(opt.train, "scenario")) {
    const std::vector<std::string> set = ScenarioSet(name);
    if (set.empty()) {
      train_names.push_back(name);
    } else {  // a named set, e.g. "robustness" (method §9)
      train_names.insert(train_names.end(), set.begin(), set.end());
    }
  }
  for (const std::string& name : train_names) {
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
    // The shipped set spans every plant, and the generic plant's (method §13)
    // every generic model (scenarios/<model>/): of those only the training
    // model's are held out. A listed scenario must fit.
    const bool other_model =
        plant == "rigid" &&
        std::filesystem::weakly_canonical(s.plant->path()) !=
            std::filesystem::weakly_canonical(plan.train.front().plant->path());
    if (opt.evaluate == "shipped" &&
        (s.plant->type_name() != plant || other_model)) {
      continue;
    }
    if (s.plant->type_name() != plant) {
      throw std::invalid_argument("--evaluate: scenario \"" + n +
                                  "\" is for plant " + s.plant->type_name() +
                                  ", the training scenarios for " + plant +
                                  "; tune one plant at a time");
    }
    plan.evaluate.push_back(std::move(s));
  }
  // Named apart as compare names them (two user files "nominal.toml": by
  // their folders), the training scenarios first in both lists.
  std::vector<std::filesystem::path> files;
  for (const Scenario& s : plan.evaluate) files.push_back(s.source);
  const std::vector<std::string> distinct = DistinctScenarioNames(files);
  for (size_t i = 0; i < plan.evaluate.size(); ++i) {
    plan.evaluate[i].name = distinct[i];
    if (i < plan.train.size()) plan.train[i].name = distinct[i];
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
  // One tuning under plan.objective, its gain files and reports in `dir`.
  auto tune_into = [&](const TuningPlan& p, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    const std::vector<ControllerReport> reports = RunTuning(
        p, runs,
        [&](const ControllerReport& r) {
          std::printf(
              "tune: %-12s %d evaluations x %zu runs: objective %s -> %s "
              "(%.1f s)\n",
              r.controller.c_str(), p.budget, runs_per_evaluation,
              Sci3(r.train_default).c_str(), Sci3(r.train_tuned).c_str(),
              r.seconds);
          WriteFileAtomically(dir / (r.controller + ".toml"), GainsToml(r, p));
        },
        [](const std::string& name) {
          std::printf("tune: %s has no tunable gain, skipped\n", name.c_str());
        });
    WriteFileAtomically(dir / "report.json", TuningReportJson(reports, p));
    WriteFileAtomically(dir / "report.md", TuningReportMarkdown(reports, p));
    std::printf("wrote %zu gain files, report.json and report.md to %s\n",
                reports.size(), dir.c_str());
    return reports;
  };
  if (opt.pareto.empty()) {
    tune_into(plan, out);
  } else {
    std::vector<ParetoPoint> points;
    for (const double rho : ParseRhoList(opt.pareto)) {
      TuningPlan p = plan;
      p.objective = Objective::Named("lqr", rho);
      std::printf("tune: rho = %s\n", FloatToml(rho).c_str());
      const std::vector<ParetoPoint> front =
          PointsOf(tune_into(p, out / RhoFolder(rho)), rho, plan.train.size());
      points.insert(points.end(), front.begin(), front.end());
    }
    std::stable_sort(points.begin(), points.end(),
                     [](const ParetoPoint& a, const ParetoPoint& b) {
                       return a.controller < b.controller;
                     });
    MarkDominated(points);
    WriteFileAtomically(out / "pareto.json", ParetoJson(points, plan));
    WriteFileAtomically(out / "pareto.csv", ParetoCsv(points));
    WriteFileAtomically(out / "pareto.md", ParetoMarkdown(points, plan));
    std::printf("wrote pareto.json, pareto.csv and pareto.md to %s\n",
                out.c_str());
  }
  std::printf("(%ld runs read back from tune.sqlite)\n", runs.reused());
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
                  "Training scenarios (one plant), comma-separated; "
                  "\"robustness\" is method §9's set; with several, each "
                  "weighs the same")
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
      ->check(CLI::NonNegativeNumber)
      ->check(FitsInt64());
  sub->add_option("-j,--jobs", opt->jobs, "Episodes run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--objective", opt->objective,
                  "rms_e (method §11; the default) or lqr: ise/T + rho * "
                  "effort/T (method §10.2; needs --rho)")
      ->check(CLI::IsMember({"rms_e", "lqr"}));
  sub->add_option("--rho", opt->rho,
                  "lqr's weight of effort against tracking, m²/N² (>= 0)");
  sub->add_option("--pareto", opt->pareto,
                  "Tune once per rho under lqr and write the Pareto front "
                  "(held-out rms_e against rms_F): \"R1,R2,...\" or "
                  "\"log:LO:HI:N\"; gain files in OUT/rho-R/");
  sub->add_option("--out", opt->out, "Output folder")->capture_default_str();
  AddMaxCyclesOption(sub, opt->max_cycles);
  return {sub, [opt] { return TuneAll(*opt); }};
}

}  // namespace rfpt::cli
