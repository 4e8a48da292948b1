#include "sweep/run_sweep.h"

#include <chrono>

#include "io/report.h"

namespace rfpt {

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
  StoreRun row;
  row.run_id = run.id;
  row.run_index = run.index;
  row.cell = run.cell;
  row.controller = run.controller;
  row.replicate = run.replicate;
  row.seed = static_cast<long>(run.seed);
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
  row.status = r.diverged_at ? "diverged" : "finished";
  row.diverged_at = r.diverged_at;
  row.metrics = MetricValues(r.metrics);
  row.wall_s = r.timing.wall_s;
  row.ns_per_step = r.timing.ns_per_step;
  return row;
}

SweepRunStats RunSweepRuns(
    const ResolvedSweep& sweep, const std::vector<const SweepRun*>& todo,
    SweepStore& store, int jobs, BatchProgress* progress,
    const std::function<void(const EpisodeResult&)>& on_done) {
  std::vector<RunSpec> specs;
  specs.reserve(todo.size());
  for (const SweepRun* r : todo)
    specs.push_back({r->controller, r->scenario, {}});
  SweepRunStats stats;
  const auto start = std::chrono::steady_clock::now();
  RunBatch(specs, jobs, progress, [&](size_t i, const EpisodeResult& r) {
    store.Insert(StoreRowOf(sweep, *todo[i], r));
    ++stats.runs;
    if (r.diverged_at) ++stats.diverged;
    stats.cycles += r.cycles_run;
    stats.episode_s += r.timing.wall_s;
    if (on_done) on_done(r);
  });
  stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return stats;
}

}  // namespace rfpt
