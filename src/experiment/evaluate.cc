// The one resumable evaluator that sweep and tune share.
#include "experiment/evaluate.h"

#include <chrono>

#include "io/report.h"

namespace rfpt {

EvaluationStats Evaluate(std::span<const PlannedRun> runs, RunLedger& ledger,
                         const EvaluateOptions& options,
                         std::vector<RunOutcome>* outcomes) {
  const auto start = std::chrono::steady_clock::now();
  EvaluationStats stats;
  if (outcomes != nullptr) outcomes->assign(runs.size(), RunOutcome{});
  const std::set<std::string> stored = ledger.StoredIds();
  std::vector<RunSpec> todo;
  std::vector<size_t> where;  // todo's index → runs' index
  for (size_t k = 0; k < runs.size(); ++k) {
    if (stored.count(runs[k].id) > 0) {
      ++stats.reused;
      if (outcomes != nullptr && options.read_back)
        (*outcomes)[k] = ledger.Stored(runs[k].id);
    } else {
      todo.push_back({runs[k].controller, runs[k].scenario, {}});
      where.push_back(k);
    }
  }
  RunBatch(todo, options.jobs, options.progress,
           [&](size_t i, const EpisodeResult& r) {
             const size_t k = where[i];
             ledger.Commit(runs[k], r);
             ++stats.runs;
             if (r.diverged_at) ++stats.diverged;
             stats.cycles += r.cycles_run;
             stats.episode_s += r.timing.wall_s;
             if (outcomes != nullptr) {
               (*outcomes)[k].diverged = r.diverged_at.has_value();
               (*outcomes)[k].metrics = MetricValues(r.metrics);
             }
             if (options.on_done) options.on_done(r);
           });
  stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return stats;
}

}  // namespace rfpt
