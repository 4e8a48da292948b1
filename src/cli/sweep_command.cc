// rfptbench sweep, sweep-merge, sweep-report (method §10): runs of a sweep
// into a resumable SQLite store, shards merged by run id, and the statistics.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>

#include "cli/commands.h"
#include "cli/progress.h"
#include "experiment/batch.h"
#include "experiment/parallel.h"
#include "io/atomic_file.h"
#include "io/report.h"
#include "io/scenario_file.h"
#include "sim/stop.h"
#include "sweep/merge.h"
#include "sweep/run_sweep.h"
#include "sweep/store.h"
#include "sweep/sweep.h"
#include "sweep/sweep_report.h"

namespace rfpt::cli {
namespace {

struct SweepOptions {
  std::string sweep;
  int jobs = DefaultJobs();
  std::string db;
  std::string shard = "0/1";
  bool resume = false;
  long max_cycles = kDefaultMaxCycles;
};

int Sweep(const SweepOptions& opt) {
  SweepShardOptions options;
  options.sweep = opt.sweep;
  options.db = opt.db;
  options.jobs = opt.jobs;
  options.shard = opt.shard;
  options.resume = opt.resume;
  options.max_cycles = opt.max_cycles;
  std::filesystem::path db;
  BatchProgress progress;
  SweepShardOutcome outcome;
  try {
    std::unique_ptr<Progress> bar;
    outcome = RunSweepShard(
        options,
        [&](const SweepShardPlan& plan) {
          for (const std::string& w : plan.warnings)
            std::fprintf(stderr, "rfptbench: warning: %s\n", w.c_str());
          db = plan.db;
          const SweepSpec& spec = plan.sweep->spec();
          std::printf(
              "sweep %s: %ld cells × %zu controllers × %d replicates = %zu "
              "runs; shard %d/%d: %zu runs, %zu already in %s, %zu to run on "
              "%d threads\n",
              spec.name.c_str(), spec.cells(), spec.controllers.size(),
              spec.replicates, plan.sweep->runs().size(), plan.shard,
              plan.shards, plan.runs, plan.stored, db.string().c_str(),
              plan.runs - plan.stored, plan.threads);
          std::fflush(stdout);
          bar = std::make_unique<Progress>("sweep", progress, false);
        },
        &progress, [&](const EpisodeResult& r) { bar->RunDone(r); });
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), std::to_string(progress.runs_done.load()) +
                                      " runs of this shard are in " +
                                      db.string() +
                                      "; run the same command again to resume");
  }
  const EvaluationStats& stats = outcome.stats;
  const double wall = stats.wall_s;
  std::printf(
      "sweep %s: %ld runs stored (%ld diverged) in %.1f s: %.2f runs/s, "
      "%.3g cycles/s; %s holds %zu of the sweep's %zu runs\n",
      outcome.name.c_str(), stats.runs, stats.diverged, wall,
      wall > 0 ? static_cast<double>(stats.runs) / wall : 0.0,
      wall > 0 ? static_cast<double>(stats.cycles) / wall : 0.0,
      outcome.db.string().c_str(), outcome.stored_total, outcome.sweep_runs);
  return kOk;
}

int Merge(const std::string& out, const std::vector<std::string>& inputs) {
  const MergeOutcome m = MergeStores(
      out, std::vector<std::filesystem::path>(inputs.begin(), inputs.end()));
  std::printf(
      "sweep-merge: %ld runs from %zu stores, %ld new, %ld already in %s; it "
      "holds %zu of the sweep's %ld runs\n",
      m.offered, m.stores, m.added, m.offered - m.added, out.c_str(), m.total,
      m.expected);
  return kOk;
}

int Report(const std::string& db, std::string out,
           const SweepReportOptions& options) {
  const SweepStore store(db);
  const SweepReport report = MakeSweepReport(store, options);
  const std::filesystem::path db_path(db);
  // Beside the store, named as it without its extension (a store named with
  // none gets "<name>-report", not itself).
  const std::filesystem::path dir =
      !out.empty() ? std::filesystem::path(out)
      : db_path.has_extension()
          ? db_path.parent_path() / db_path.stem()
          : db_path.parent_path() / (db_path.filename().string() + "-report");
  EnsureWritableDirectory(dir);
  std::vector<std::unique_ptr<AtomicFile>> files;
  for (const auto& [name, text] :
       {std::pair<const char*, const std::string*>{"report.json", &report.json},
        {"report.csv", &report.csv},
        {"report.md", &report.markdown}}) {
    files.push_back(std::make_unique<AtomicFile>(dir / name));
    files.back()->Write(*text);
    files.back()->Close();
  }
  for (auto& f : files) f->Commit();
  std::fputs(report.markdown.c_str(), stdout);
  std::printf("\nwrote %s/report.{json,csv,md}\n", dir.string().c_str());
  return kOk;
}

}  // namespace

Command AddSweepCommand(CLI::App& app) {
  auto opt = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Run a sweep (method §10: cells × controllers × replicates) into an "
      "SQLite store; a re-run or --resume skips the runs already stored");
  sub->add_option("sweep", opt->sweep,
                  "A shipped sweep's name (sweeps/*.toml) or a .toml path")
      ->required();
  sub->add_option("-j,--jobs", opt->jobs, "Episodes run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--db", opt->db,
                  "The store (default results/sweeps/<sweep>.sqlite)");
  sub->add_option("--shard", opt->shard,
                  "Run only shard K of N: the runs whose index ≡ K (mod N)")
      ->capture_default_str();
  sub->add_flag("--resume", opt->resume,
                "Continue the store, which must exist (a plain re-run also "
                "continues it)");
  AddMaxCyclesOption(sub, opt->max_cycles);
  return {sub, [opt] { return Sweep(*opt); }};
}

Command AddSweepMergeCommand(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* sub = app.add_subcommand(
      "sweep-merge",
      "Union sweep stores (shards) into OUT by run id; idempotent; the same "
      "id with other numbers is an error and changes nothing");
  sub->add_option("out", *out, "The merged store (created when absent)")
      ->required();
  sub->add_option("inputs", *inputs, "The stores to merge in")
      ->required()
      ->expected(1, -1);
  return {sub, [out, inputs] { return Merge(*out, *inputs); }};
}

Command AddSweepReportCommand(CLI::App& app) {
  auto db = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto metrics = std::make_shared<std::string>();
  auto options = std::make_shared<SweepReportOptions>();
  std::string defaults;
  for (const std::string& m : options->metrics)
    defaults += (defaults.empty() ? "" : ",") + m;
  CLI::App* sub = app.add_subcommand(
      "sweep-report",
      "Method §10's statistics of a sweep store per cell and controller "
      "(median, IQM, mean with 95 % bootstrap CI, CVaR0.9, divergence rate, "
      "P(improvement) over a baseline) as JSON, CSV and Markdown");
  sub->add_option("db", *db, "The sweep store")->required();
  sub->add_option("--out", *out,
                  "Output folder (default: next to the store, named as it)");
  sub->add_option("--baseline", options->baseline,
                  "The controller the others are compared with")
      ->capture_default_str();
  CLI::Option* metrics_option =
      sub->add_option("--metrics", *metrics,
                      "Comma-separated metrics (default " + defaults + ")");
  return {sub, [db, out, metrics, options, metrics_option] {
            SweepReportOptions o = *options;
            // Given, even empty: the list as written (empty is refused).
            if (metrics_option->count() > 0)
              o.metrics = SplitList(*metrics, "metric");
            return Report(*db, *out, o);
          }};
}

}  // namespace rfpt::cli
