// A sweep's runs through the one evaluator (experiment/evaluate.h) into its
// store: the machinery `rfptbench sweep`, `tune` and the sweep benchmark
// share.
#pragma once

#include <functional>
#include <vector>

#include "experiment/evaluate.h"
#include "sweep/store.h"
#include "sweep/sweep.h"

namespace rfpt {

// The evaluator's ledger over a sweep store; `row_of` makes a finished run's
// row (its index, cell and axis values are the caller's to give).
class StoreLedger final : public RunLedger {
 public:
  using RowOf =
      std::function<StoreRun(const PlannedRun&, const EpisodeResult&)>;
  StoreLedger(SweepStore& store, RowOf row_of)
      : store_(store), row_of_(std::move(row_of)) {}

  std::set<std::string> StoredIds() const override { return store_.RunIds(); }
  RunOutcome Stored(const std::string& id) const override;
  void Commit(const PlannedRun& run, const EpisodeResult& result) override {
    store_.Insert(row_of_(run, result));
  }

 private:
  SweepStore& store_;
  RowOf row_of_;
};

// The store's row of a finished (or diverged) run, its index, cell and axis
// values left to the caller.
StoreRun StoreRowOf(const std::string& run_id, const std::string& controller,
                    const Scenario& scenario, const EpisodeResult& result);

// The store's header for this sweep.
StoreHeader StoreHeaderOf(const ResolvedSweep& sweep);
// The store's row of one run of the sweep.
StoreRun StoreRowOf(const ResolvedSweep& sweep, const SweepRun& run,
                    const EpisodeResult& result);

// Runs those of `runs` that `store` does not hold on `jobs` threads, each
// inserted into `store` (its own transaction) as it finishes; `on_done` (may
// be empty) is called after each insert, serialised. Throws what RunBatch
// throws (Interrupted on a signal; the runs stored so far stay).
EvaluationStats RunSweepRuns(
    const ResolvedSweep& sweep, const std::vector<const SweepRun*>& runs,
    SweepStore& store, int jobs, BatchProgress* progress = nullptr,
    const std::function<void(const EpisodeResult&)>& on_done = {});

}  // namespace rfpt
