// A sweep's runs through the one evaluator (experiment/evaluate.h) into its
// store: the machinery `rfptbench sweep`, `tune` and the sweep benchmark
// share.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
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

// What `rfptbench sweep` (and the Python module's sweep()) runs: one shard
// of a sweep file into its store.
struct SweepShardOptions {
  std::string sweep;         // a shipped sweep's name or a .toml path
  std::filesystem::path db;  // empty: results/sweeps/<sweep>.sqlite
  int jobs = 1;
  std::string shard = "0/1";  // "K/N"
  bool resume = false;        // the store must exist
  long max_cycles = kDefaultMaxCycles;
};

// The shard as planned, before any run starts.
struct SweepShardPlan {
  const ResolvedSweep* sweep = nullptr;
  std::vector<std::string> warnings;  // the sweep file's
  std::filesystem::path db;
  int shard = 0, shards = 1;
  size_t runs = 0;    // of the shard
  size_t stored = 0;  // of those, already in the store
  int threads = 1;    // that the runs to make get
};

struct SweepShardOutcome {
  std::string name;  // the sweep's
  std::filesystem::path db;
  EvaluationStats stats;
  size_t stored_total = 0;  // runs in the store afterwards
  size_t sweep_runs = 0;    // of the whole sweep (every shard)
};

// Resolves the sweep file (ScenarioError), opens or creates the store
// (StoreError; its folder is made), tells `on_plan` (may be empty) what it is
// about to do, then runs the shard's runs that the store lacks (RunSweepRuns;
// Interrupted on a signal, the runs stored so far stay).
SweepShardOutcome RunSweepShard(
    const SweepShardOptions& options,
    const std::function<void(const SweepShardPlan&)>& on_plan = {},
    BatchProgress* progress = nullptr,
    const std::function<void(const EpisodeResult&)>& on_done = {});

}  // namespace rfpt
