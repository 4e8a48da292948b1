// Many episodes on a thread pool, results in the order given.
#include "experiment/batch.h"

#include <cmath>
#include <mutex>

#include "experiment/parallel.h"
#include "io/atomic_file.h"
#include "io/report.h"
#include "io/trace.h"
#include "sim/stop.h"

namespace rfpt {

std::unique_ptr<Controller> MakeController(const Scenario& scenario,
                                           std::string_view controller) {
  const ControllerDefinition& def = ControllerNamed(controller);
  const ControllerConfig config{scenario.plant->timestep(),
                                scenario.GainsFor(controller),
                                scenario.InitialModel()};
  return rfpt::MakeController(def, *scenario.plant, config);
}

EpisodeResult RunOne(const RunSpec& spec, std::atomic<long>* cycles_done) {
  const Scenario& s = *spec.scenario;
  std::unique_ptr<Controller> controller = MakeController(s, spec.controller);
  if (spec.out_dir.empty()) {
    Episode episode(s, std::move(controller), spec.trace);
    return episode.Run(cycles_done);
  }
  EnsureWritableDirectory(spec.out_dir);
  const std::unique_ptr<TraceFile> trace =
      OpenTrace(s.trace, spec.out_dir, *s.plant);
  EpisodeResult result;
  {
    Episode episode(s, std::move(controller), trace.get());
    result = episode.Run(cycles_done);
  }
  // A run folder gets both files or neither new one: both are written in full
  // under temporary names before either is renamed (renames need no space).
  if (trace) trace->Close();
  AtomicFile summary(spec.out_dir / "summary.json");
  summary.Write(RunSummaryJson(result));
  summary.Close();
  if (trace) trace->Commit();
  summary.Commit();
  return result;
}

std::vector<EpisodeResult> RunBatch(
    const std::vector<RunSpec>& specs, int jobs, BatchProgress* progress,
    const std::function<void(size_t, const EpisodeResult&)>& on_done) {
  if (progress != nullptr) {
    progress->runs_total = static_cast<int>(specs.size());
    for (const RunSpec& s : specs)
      progress->cycles_total += s.scenario->cycles();
  }

  std::vector<EpisodeResult> results(specs.size());
  std::mutex done_mutex;  // serialises progress and on_done
  ForEachOnThreads(specs.size(), jobs, [&](size_t i) {
    ThrowIfStopRequested();  // between runs, however short they are
    results[i] = RunOne(specs[i],
                        progress != nullptr ? &progress->cycles_done : nullptr);
    const std::lock_guard lock(done_mutex);
    if (progress != nullptr) ++progress->runs_done;
    if (on_done) on_done(i, results[i]);  // e.g. the store takes the run
  });
  return results;
}

}  // namespace rfpt
