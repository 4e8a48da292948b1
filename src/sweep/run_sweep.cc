// A sweep's runs through the one evaluator into its store.
#include "sweep/run_sweep.h"

#include <algorithm>
#include <set>
#include <tuple>

#include "io/atomic_file.h"
#include "io/report.h"
#include "sweep/sweep_file.h"

namespace rfpt {

RunOutcome StoreLedger::Stored(const std::string& id) const {
  RunOutcome o;
  if (const std::optional<StoreRun> row = store_.Find(id)) {
    o.diverged = row->status == "diverged";
    o.metrics = row->metrics;
  }
  return o;
}

StoreRun StoreRowOf(const std::string& run_id, const std::string& controller,
                    const Scenario& scenario, const EpisodeResult& r) {
  StoreRun row;
  row.run_id = run_id;
  row.controller = controller;
  row.replicate = static_cast<long>(scenario.replicate);
  row.seed = static_cast<long>(scenario.seed);
  row.status = r.diverged_at ? "diverged" : "finished";
  row.diverged_at = r.diverged_at;
  row.metrics = MetricValues(r.metrics);
  row.wall_s = r.timing.wall_s;
  row.ns_per_step = r.timing.ns_per_step;
  return row;
}

StoreHeader StoreHeaderOf(const ResolvedSweep& sweep) {
  StoreHeader h;
  h.name = sweep.spec().name;
  h.hash = sweep.hash();
  h.spec_json = sweep.Json();
  h.sweep_file = sweep.spec().text;
  h.tool_version = RFPT_VERSION;
  for (const SweepAxis& a : sweep.spec().axes) h.axis_keys.push_back(a.key);
  h.runs_expected = static_cast<long>(sweep.runs().size());
  return h;
}

StoreRun StoreRowOf(const ResolvedSweep& sweep, const SweepRun& run,
                    const EpisodeResult& r) {
  StoreRun row = StoreRowOf(run.id, run.controller, *run.scenario, r);
  row.run_index = run.index;
  row.cell = run.cell;
  const std::vector<int> values = sweep.CellValues(run.cell);
  for (size_t a = 0; a < values.size(); ++a) {
    const SweepValue& v =
        sweep.spec().axes[a].values[static_cast<size_t>(values[a])];
    if (v.number) {
      row.axis_values.emplace_back(*v.number);
    } else {
      row.axis_values.emplace_back(v.toml);
    }
  }
  return row;
}

EvaluationStats RunSweepRuns(
    const ResolvedSweep& sweep, const std::vector<const SweepRun*>& runs,
    SweepStore& store, int jobs, BatchProgress* progress,
    const std::function<void(const EpisodeResult&)>& on_done) {
  std::vector<PlannedRun> planned;
  planned.reserve(runs.size());
  for (size_t i = 0; i < runs.size(); ++i)
    planned.push_back({runs[i]->id, runs[i]->controller, runs[i]->scenario, i});
  StoreLedger ledger(store, [&](const PlannedRun& p, const EpisodeResult& r) {
    return StoreRowOf(sweep, *runs[p.tag], r);
  });
  EvaluateOptions options;
  options.jobs = jobs;
  options.progress = progress;
  options.read_back = false;
  options.on_done = on_done;
  return Evaluate(planned, ledger, options);
}

SweepShardOutcome RunSweepShard(
    const SweepShardOptions& options,
    const std::function<void(const SweepShardPlan&)>& on_plan,
    BatchProgress* progress,
    const std::function<void(const EpisodeResult&)>& on_done) {
  SweepShardPlan plan;
  std::tie(plan.shard, plan.shards) = ParseShard(options.shard);
  SweepSpec parsed = LoadSweepFile(ResolveSweepFile(options.sweep));
  plan.warnings = parsed.warnings;
  const ResolvedSweep sweep(std::move(parsed), options.max_cycles);
  plan.sweep = &sweep;
  plan.db = options.db.empty() ? std::filesystem::path("results") / "sweeps" /
                                     (sweep.spec().name + ".sqlite")
                               : options.db;
  if (!plan.db.parent_path().empty())
    EnsureWritableDirectory(plan.db.parent_path());
  SweepStore store(plan.db, StoreHeaderOf(sweep), options.resume);

  // The evaluator skips the runs already stored; counted here to be said.
  const std::set<std::string> stored = store.RunIds();
  const std::vector<const SweepRun*> mine =
      sweep.Shard(plan.shard, plan.shards);
  plan.runs = mine.size();
  plan.stored = static_cast<size_t>(std::count_if(
      mine.begin(), mine.end(),
      [&](const SweepRun* r) { return stored.count(r->id) != 0; }));
  plan.threads = std::max(
      1,
      std::min<int>(options.jobs, static_cast<int>(plan.runs - plan.stored)));
  if (on_plan) on_plan(plan);

  SweepShardOutcome outcome;
  outcome.name = sweep.spec().name;
  outcome.db = plan.db;
  outcome.stats =
      RunSweepRuns(sweep, mine, store, options.jobs, progress, on_done);
  outcome.stored_total = store.RunIds().size();
  outcome.sweep_runs = sweep.runs().size();
  return outcome;
}

}  // namespace rfpt
