// Running a sweep's runs into its store: the machinery `rfptbench sweep` and
// the sweep benchmark share.
#pragma once

#include <functional>
#include <vector>

#include "experiment/batch.h"
#include "sweep/store.h"
#include "sweep/sweep.h"

namespace rfpt {

// The store's header for this sweep.
StoreHeader StoreHeaderOf(const ResolvedSweep& sweep);
// The store's row of one finished (or diverged) run.
StoreRun StoreRowOf(const ResolvedSweep& sweep, const SweepRun& run,
                    const EpisodeResult& result);

struct SweepRunStats {
  long runs = 0;  // stored now
  long diverged = 0;
  long cycles = 0;       // control cycles of the runs
  double wall_s = 0;     // of the whole call
  double episode_s = 0;  // the episodes' own wall time, summed
};

// Runs `todo` on `jobs` threads, inserting each run into `store` (its own
// transaction) as it finishes; `on_done` (may be empty) is called after each
// insert, serialised. Throws what RunBatch throws (Interrupted on a signal;
// the runs stored so far stay).
SweepRunStats RunSweepRuns(
    const ResolvedSweep& sweep, const std::vector<const SweepRun*>& todo,
    SweepStore& store, int jobs, BatchProgress* progress = nullptr,
    const std::function<void(const EpisodeResult&)>& on_done = {});

}  // namespace rfpt
