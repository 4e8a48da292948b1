// A sweep's runs through the one evaluator into its store.
#include "sweep/run_sweep.h"

#include "io/report.h"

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

}  // namespace rfpt
