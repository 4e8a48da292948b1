// The one resumable evaluator, which `sweep` and `tune` share: planned runs
// in, outcomes out, on a thread pool. Each finished run is committed to the
// ledger (the sweep store) as it finishes, in its own transaction, and a run
// whose id the ledger already holds is read back instead of run again, so an
// interrupted evaluation resumes where it stopped and gives the same numbers.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "experiment/batch.h"

namespace rfpt {

// One run to make: its identity (experiment/run_id.h), its controller and its
// fully bound scenario (seed, replicate and duration set).
struct PlannedRun {
  std::string id;
  std::string controller;
  const Scenario* scenario = nullptr;
  size_t tag = 0;  // the caller's own (e.g. an index into its list of runs)
};

// What a run gave, as the store keeps it.
struct RunOutcome {
  bool diverged = false;
  std::vector<double> metrics;  // in MetricNames() order (io/report.h)
};

// Where finished runs go and where runs finished before are found.
class RunLedger {
 public:
  virtual ~RunLedger() = default;
  // The ids already held (asked once per evaluation).
  virtual std::set<std::string> StoredIds() const = 0;
  // The outcome stored under `id` (one of StoredIds()).
  virtual RunOutcome Stored(const std::string& id) const = 0;
  // Commits one finished run; called serialised, as each run finishes.
  virtual void Commit(const PlannedRun& run, const EpisodeResult& result) = 0;
};

struct EvaluateOptions {
  int jobs = 1;
  BatchProgress* progress = nullptr;  // advanced for the runs made
  // Whether the outcomes of runs already stored are read back (tune needs
  // them; a sweep only skips them).
  bool read_back = true;
  // Called after each commit, serialised (e.g. a progress line).
  std::function<void(const EpisodeResult&)> on_done;
};

struct EvaluationStats {
  long reused = 0;  // already in the ledger
  long runs = 0;    // made now
  long diverged = 0;
  long cycles = 0;       // control cycles of the runs made
  double wall_s = 0;     // of the whole call
  double episode_s = 0;  // the episodes' own wall time, summed
};

// Runs every planned run whose id `ledger` does not hold, on up to
// options.jobs threads, committing each as it finishes. `outcomes` (may be
// null) gets one entry per planned run, in their order (empty metrics for a
// stored run when read_back is off). Throws what RunBatch throws
// (Interrupted on a signal: every run committed so far stays).
EvaluationStats Evaluate(std::span<const PlannedRun> runs, RunLedger& ledger,
                         const EvaluateOptions& options,
                         std::vector<RunOutcome>* outcomes = nullptr);

}  // namespace rfpt
