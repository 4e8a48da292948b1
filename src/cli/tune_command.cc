// rfptbench tune (method §11): every controller's tunable gains searched with
// the same budget on training replicates, then default and tuned gains
// compared on replicates the search never saw and on the other scenarios.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "cli/commands.h"
#include "control/gains.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "io/atomic_file.h"
#include "io/json.h"
#include "io/report.h"
#include "io/scenario_file.h"
#include "io/toml_parse.h"
#include "sweep/hash.h"
#include "sweep/stats.h"
#include "sweep/store.h"
#include "tune/tuner.h"

namespace rfpt::cli {
namespace {

// Method §11: a diverged run counts as this rms_e.
constexpr double kDivergedObjective = 1.0;
// The held-out replicates: indices the search never uses.
constexpr uint64_t kHeldOutFirstReplicate = 1000;

struct TuneOptions {
  std::string controllers = "all";
  std::string train = "disturbed";
  std::string evaluate = "shipped";
  int budget = 60;
  int replicates = 3;
  int held_out = 3;
  double duration = 0;
  long long seed = 0;
  int jobs =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "results/tuned";
  long max_cycles = kDefaultMaxCycles;
};

// The gains of `controller` as the search sees them: each tunable gain it
// declares, from the training scenario's value (clamped into the interval).
std::vector<TuneDimension> DimensionsOf(const ControllerInfo& controller,
                                        const Scenario& scenario) {
  const GainValues start = scenario.GainsFor(controller.name);
  std::vector<TuneDimension> dims;
  for (const Gain g : controller.gains) {
    const GainSpec& spec = SpecOf(g);
    if (!spec.tunable) continue;
    dims.push_back({std::string(spec.name), spec.tune_min, spec.tune_max,
                    spec.log_scale,
                    std::clamp(start[g], spec.tune_min, spec.tune_max)});
  }
  return dims;
}

// Every run of a tuning, in OUT/tune.sqlite (the sweep store): a killed
// tuning, run again with the same options, reads the runs it had finished
// instead of running them again, and so follows the same search.
class TuneRuns {
 public:
  TuneRuns(const std::filesystem::path& file, const StoreHeader& header)
      : store_(file, header),
        rms_index_(RmsIndex()),
        next_index_(static_cast<long>(store_.RunIds().size())),
        stored_at_start_(next_index_) {}

  // rms_e of `controller` with `gains` on `replicates` replicates (from
  // `first`) of each scenario, a diverged run as kDivergedObjective; in the
  // order scenario, replicate. Runs already in the store are read back.
  std::vector<double> Values(const std::vector<const Scenario*>& bases,
                             const std::string& controller,
                             const GainOverrides& gains, uint64_t first,
                             int replicates, int jobs) {
    std::vector<Scenario> runs;
    std::vector<std::string> ids;
    runs.reserve(bases.size() * static_cast<size_t>(replicates));
    for (const Scenario* base : bases) {
      for (int r = 0; r < replicates; ++r) {
        Scenario s = *base;
        for (const auto& [name, value] : gains)
          s.controller_gains[controller][name] = value;
        s.replicate = first + static_cast<uint64_t>(r);
        ids.push_back(RunId(s, controller, gains));
        runs.push_back(std::move(s));
      }
    }
    std::vector<double> values(runs.size());
    std::vector<RunSpec> todo;
    std::vector<size_t> where;
    for (size_t k = 0; k < runs.size(); ++k) {
      if (const auto stored = store_.Find(ids[k])) {
        values[k] = stored->status == "diverged" ? kDivergedObjective
                                                 : stored->metrics[rms_index_];
        ++reused_;
      } else {
        todo.push_back({controller, &runs[k], {}});
        where.push_back(k);
      }
    }
    RunBatch(todo, jobs, nullptr, [&](size_t i, const EpisodeResult& r) {
      const size_t k = where[i];
      values[k] = r.diverged_at ? kDivergedObjective : r.metrics.rms_e;
      StoreRun row;
      row.run_id = ids[k];
      row.run_index = next_index_++;
      row.controller = controller;
      row.replicate = static_cast<long>(runs[k].replicate);
      row.seed = static_cast<long>(runs[k].seed);
      row.axis_values = {runs[k].name, GainsText(gains)};
      row.status = r.diverged_at ? "diverged" : "finished";
      row.diverged_at = r.diverged_at;
      row.metrics = MetricValues(r.metrics);
      row.wall_s = r.timing.wall_s;
      row.ns_per_step = r.timing.ns_per_step;
      store_.Insert(row);
    });
    return values;
  }

  long reused() const { return reused_; }
  long stored_at_start() const { return stored_at_start_; }

  static std::string GainsText(const GainOverrides& gains) {
    std::string t;
    for (const auto& [name, value] : gains) {
      char b[64];
      std::snprintf(b, sizeof(b), "%s=%.17g", name.c_str(), value);
      t += (t.empty() ? "" : ",") + std::string(b);
    }
    return t;
  }

 private:
  static size_t RmsIndex() {
    const std::vector<std::string> names = MetricNames();
    return static_cast<size_t>(std::find(names.begin(), names.end(), "rms_e") -
                               names.begin());
  }
  static std::string RunId(const Scenario& s, const std::string& controller,
                           const GainOverrides& gains) {
    char d[32];
    std::snprintf(d, sizeof(d), "%.17g", s.duration);
    Fnv128 h;
    h.Add("rfptbench tune run v1")
        .Add(controller)
        .Add(s.name)
        .Add(GainsText(gains))
        .Add(std::to_string(s.seed))
        .Add(std::to_string(s.replicate))
        .Add(d);
    return h.Hex();
  }

  SweepStore store_;
  size_t rms_index_;
  long next_index_;
  long stored_at_start_;
  long reused_ = 0;
};

GainOverrides AsOverrides(const std::vector<TuneDimension>& dims,
                          const std::vector<double>& gains) {
  GainOverrides o;
  for (size_t i = 0; i < dims.size(); ++i) o[dims[i].name] = gains[i];
  return o;
}

struct Comparison {
  std::string scenario;
  std::vector<double> by_default, tuned;
};

struct ControllerReport {
  std::string controller;
  std::vector<TuneDimension> dims;
  std::vector<double> tuned_gains;
  double train_default = 0, train_tuned = 0;
  std::vector<double> best_so_far;
  std::vector<Comparison> held_out;
  double seconds = 0;
};

void WriteInterval(JsonWriter& w, const std::vector<double>& v,
                   const std::string& stream) {
  const auto [lo, hi] =
      BootstrapMeanInterval(v, kBootstrapResamples, kBootstrapSeed, stream);
  w.BeginObject();
  w.Key("mean").Value(Mean(v));
  w.Key("ci95").BeginArray().Value(lo).Value(hi).EndArray();
  w.Key("median").Value(Median(v));
  w.Key("diverged")
      .Value(static_cast<long>(
          std::count(v.begin(), v.end(), kDivergedObjective)));
  w.Key("runs").Value(static_cast<long>(v.size()));
  w.EndObject();
}

std::string Sci(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3e", v);
  return b;
}

std::string MeanWithInterval(const std::vector<double>& v,
                             const std::string& stream) {
  const auto [lo, hi] =
      BootstrapMeanInterval(v, kBootstrapResamples, kBootstrapSeed, stream);
  return Sci(Mean(v)) + " [" + Sci(lo) + ", " + Sci(hi) + "]";
}

std::string CommandLine(const TuneOptions& opt) {
  std::string c = "rfptbench tune -c " + opt.controllers + " -s " + opt.train +
                  " --budget " + std::to_string(opt.budget) + " --replicates " +
                  std::to_string(opt.replicates) + " --held-out " +
                  std::to_string(opt.held_out) + " --seed " +
                  std::to_string(opt.seed);
  if (opt.duration > 0) {
    char b[32];
    std::snprintf(b, sizeof(b), " --duration %g", opt.duration);
    c += b;
  }
  return c;
}

std::string GainsToml(const ControllerReport& r, const TuneOptions& opt) {
  std::string t = "# Tuned gains of " + r.controller +
                  " (method §11), loadable with `compare --gains DIR`.\n"
                  "# Made by: " +
                  CommandLine(opt) +
                  "\n"
                  "# Objective, mean rms_e over the training runs: default " +
                  Sci(r.train_default) + ", tuned " + Sci(r.train_tuned) +
                  "\n[gains." + r.controller + "]\n";
  for (size_t i = 0; i < r.dims.size(); ++i) {
    char b[64];
    std::snprintf(b, sizeof(b), "%.17g", r.tuned_gains[i]);
    t += r.dims[i].name + " = " + b + "\n";
  }
  return t;
}

std::string ReportJson(const std::vector<ControllerReport>& reports,
                       const TuneOptions& opt) {
  JsonWriter w;
  w.BeginObject();
  w.Key("command").Value(CommandLine(opt));
  w.Key("optimiser").Value("NLopt GN_CRS2_LM");
  w.Key("budget").Value(static_cast<long>(opt.budget));
  w.Key("training_replicates").Value(static_cast<long>(opt.replicates));
  w.Key("held_out_replicates").Value(static_cast<long>(opt.held_out));
  w.Key("held_out_first_replicate")
      .Value(static_cast<long>(kHeldOutFirstReplicate));
  w.Key("diverged_counts_as").Value(kDivergedObjective);
  w.Key("controllers").BeginArray();
  for (const ControllerReport& r : reports) {
    w.BeginObject();
    w.Key("controller").Value(r.controller);
    w.Key("gains").BeginArray();
    for (size_t i = 0; i < r.dims.size(); ++i) {
      const TuneDimension& d = r.dims[i];
      w.BeginObject();
      w.Key("name").Value(d.name);
      w.Key("interval").BeginArray().Value(d.lo).Value(d.hi).EndArray();
      w.Key("log_scale").Value(d.log_scale);
      w.Key("default").Value(d.start);
      w.Key("tuned").Value(r.tuned_gains[i]);
      w.EndObject();
    }
    w.EndArray();
    w.Key("train_objective")
        .BeginObject()
        .Key("default")
        .Value(r.train_default)
        .Key("tuned")
        .Value(r.train_tuned)
        .EndObject();
    w.Key("best_so_far").BeginArray();
    for (double v : r.best_so_far) w.Value(v);
    w.EndArray();
    w.Key("held_out").BeginArray();
    for (const Comparison& c : r.held_out) {
      w.BeginObject();
      w.Key("scenario").Value(c.scenario);
      w.Key("default");
      WriteInterval(w, c.by_default, r.controller + ":" + c.scenario + ":d");
      w.Key("tuned");
      WriteInterval(w, c.tuned, r.controller + ":" + c.scenario + ":t");
      w.EndObject();
    }
    w.EndArray();
    w.Key("wall_s").Value(r.seconds);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string ReportMarkdown(const std::vector<ControllerReport>& reports,
                           const TuneOptions& opt) {
  std::string md = "# Tuned gains (method §11)\n\n`" + CommandLine(opt) +
                   "`: NLopt's CRS2 (GN_CRS2_LM), " +
                   std::to_string(opt.budget) +
                   " evaluations per controller, each the mean rms_e of " +
                   std::to_string(opt.replicates) +
                   " training replicates per training scenario (a diverged "
                   "run counts as 1). Held out: replicates " +
                   std::to_string(kHeldOutFirstReplicate) + "–" +
                   std::to_string(kHeldOutFirstReplicate + opt.held_out - 1) +
                   " of every scenario below; mean rms_e with its 95 % "
                   "bootstrap interval.\n\n";
  md +=
      "| controller | gains (default → tuned) | train default | train tuned "
      "|\n|---|---|---:|---:|\n";
  for (const ControllerReport& r : reports) {
    std::string g;
    for (size_t i = 0; i < r.dims.size(); ++i) {
      char b[96];
      std::snprintf(b, sizeof(b), "%s%s %.3g → %.3g", i ? ", " : "",
                    r.dims[i].name.c_str(), r.dims[i].start, r.tuned_gains[i]);
      g += b;
    }
    md += "| " + r.controller + " | " + g + " | " + Sci(r.train_default) +
          " | " + Sci(r.train_tuned) + " |\n";
  }
  md += "\n| controller | scenario | default | tuned |\n|---|---|---:|---:|\n";
  for (const ControllerReport& r : reports) {
    for (const Comparison& c : r.held_out) {
      md += "| " + r.controller + " | " + c.scenario + " | " +
            MeanWithInterval(c.by_default,
                             r.controller + ":" + c.scenario + ":d") +
            " | " +
            MeanWithInterval(c.tuned, r.controller + ":" + c.scenario + ":t") +
            " |\n";
    }
  }
  return md;
}

int TuneAll(const TuneOptions& opt) {
  const std::vector<std::string> controllers =
      ParseControllerList(opt.controllers);
  if (opt.budget < 1) {
    throw std::invalid_argument("--budget must be at least 1, got " +
                                std::to_string(opt.budget));
  }
  auto load = [&opt](const std::string& name) {
    Scenario s = LoadScenarioFile(ResolveScenario(name));
    ApplyDuration(s, opt.duration, opt.max_cycles);
    return s;
  };
  std::vector<Scenario> train;
  for (const std::string& s : SplitList(opt.train, "scenario"))
    train.push_back(load(s));
  const std::string plant = train.front().plant->type_name();
  for (const Scenario& s : train) {
    if (s.plant->type_name() != plant) {
      throw std::invalid_argument("the training scenarios are for plants " +
                                  plant + " and " + s.plant->type_name() +
                                  "; tune one plant at a time");
    }
  }
  // The report's scenarios: the training ones (held-out replicates), then
  // every other shipped scenario of the plant, or the listed ones.
  std::vector<Scenario> evaluate = train;
  std::vector<std::string> names;
  if (opt.evaluate == "shipped") {
    names = ShippedScenarioNames();
  } else if (opt.evaluate != "none") {
    names = SplitList(opt.evaluate, "scenario");
  }
  for (const std::string& n : names) {
    const bool trained =
        std::any_of(train.begin(), train.end(),
                    [&n](const Scenario& s) { return s.name == n; });
    if (trained) continue;
    Scenario s = load(n);
    if (s.plant->type_name() != plant) {
      // The shipped set spans every plant; a listed scenario must fit.
      if (opt.evaluate == "shipped") continue;
      throw std::invalid_argument("--evaluate: scenario \"" + n +
                                  "\" is for plant " + s.plant->type_name() +
                                  ", the training scenarios for " + plant +
                                  "; tune one plant at a time");
    }
    evaluate.push_back(std::move(s));
  }
  std::vector<const Scenario*> train_ptrs, eval_ptrs;
  for (const Scenario& s : train) train_ptrs.push_back(&s);
  for (const Scenario& s : evaluate) eval_ptrs.push_back(&s);

  const std::filesystem::path out(opt.out);
  EnsureWritableDirectory(out);
  const DirectoryLock lock(out);
  // The store belongs to these options and scenario files: another tuning
  // into the same folder is refused by name (StoreError).
  StoreHeader header;
  header.name = "tune";
  {
    Fnv128 h;
    h.Add("rfptbench tune v1").Add(CommandLine(opt)).Add(opt.evaluate);
    for (const Scenario& s : evaluate)
      h.Add(s.name).Add(ReadTextFile(ResolveScenario(s.name), "scenario"));
    header.hash = h.Hex();
  }
  {
    JsonWriter spec;
    spec.BeginObject().Key("command").Value(CommandLine(opt)).EndObject();
    header.spec_json = spec.str();
  }
  header.sweep_file = CommandLine(opt);
  header.tool_version = RFPT_VERSION;
  header.axis_keys = {"scenario", "gains"};
  std::optional<TuneRuns> opened;
  try {
    opened.emplace(out / "tune.sqlite", header);
  } catch (const StoreError& e) {
    if (std::string(e.what()).find("with other runs") == std::string::npos)
      throw;
    throw StoreError((out / "tune.sqlite").string() +
                     ": holds the runs of another tuning (other options or "
                     "scenario files); give another --out, or delete the file "
                     "to start over");
  }
  TuneRuns& store = *opened;
  if (store.stored_at_start() > 0) {
    std::printf("tune: resuming: %ld runs already in %s\n",
                store.stored_at_start(), (out / "tune.sqlite").c_str());
  }
  std::vector<ControllerReport> reports;
  for (const std::string& name : controllers) {
    const auto start = std::chrono::steady_clock::now();
    const ControllerInfo& info = ControllerNamed(name);
    ControllerReport r;
    r.controller = name;
    r.dims = DimensionsOf(info, train.front());
    if (r.dims.empty()) {
      std::printf("tune: %s has no tunable gain, skipped\n", name.c_str());
      continue;
    }
    const TuneSettings settings{opt.budget, static_cast<uint64_t>(opt.seed)};
    const TuneResult result =
        Tune(r.dims, settings, [&](const std::vector<double>& gains) {
          return Mean(store.Values(train_ptrs, name, AsOverrides(r.dims, gains),
                                   0, opt.replicates, opt.jobs));
        });
    r.tuned_gains = result.evaluations[result.best].gains;
    r.train_tuned = result.evaluations[result.best].objective;
    r.train_default = result.evaluations.front().objective;  // the start
    r.best_so_far = result.best_so_far;
    std::vector<double> defaults;
    for (const TuneDimension& d : r.dims) defaults.push_back(d.start);
    for (const Scenario* s : eval_ptrs) {
      Comparison c{s->name, {}, {}};
      c.by_default =
          store.Values({s}, name, AsOverrides(r.dims, defaults),
                       kHeldOutFirstReplicate, opt.held_out, opt.jobs);
      c.tuned = store.Values({s}, name, AsOverrides(r.dims, r.tuned_gains),
                             kHeldOutFirstReplicate, opt.held_out, opt.jobs);
      r.held_out.push_back(std::move(c));
    }
    r.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    std::printf(
        "tune: %-12s %d evaluations x %zu runs: objective %s -> %s (%.1f s)\n",
        name.c_str(), opt.budget, train.size() * opt.replicates,
        Sci(r.train_default).c_str(), Sci(r.train_tuned).c_str(), r.seconds);
    WriteFileAtomically(out / (name + ".toml"), GainsToml(r, opt));
    reports.push_back(std::move(r));
  }
  WriteFileAtomically(out / "report.json", ReportJson(reports, opt));
  WriteFileAtomically(out / "report.md", ReportMarkdown(reports, opt));
  std::printf(
      "wrote %zu gain files, report.json and report.md to %s (%ld runs read "
      "back from tune.sqlite)\n",
      reports.size(), out.c_str(), store.reused());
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
