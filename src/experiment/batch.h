// Many episodes on a thread pool: the scenarios' shared read-only plants, one
// mjData per episode, results in the order the runs were given (so --jobs
// never changes output).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/episode.h"

namespace rfpt {

struct RunSpec {
  std::string controller;
  const Scenario* scenario = nullptr;
  // When non-empty, the run writes <out_dir>/summary.json and its trace as
  // the scenario's `trace` says (trace.csv, trace.h5 or none).
  std::filesystem::path out_dir;
  // Without an out_dir: where the trace goes (null: nowhere), e.g. the Python
  // module's arrays. One sink per run.
  CycleSink* trace = nullptr;
};

struct BatchProgress {
  std::atomic<long> cycles_done{0};
  long cycles_total = 0;
  std::atomic<int> runs_done{0};
  int runs_total = 0;
};

// Runs every spec on up to `jobs` threads; fills in `progress`'s totals, then
// advances it. `on_done` (may be empty) is called, serialised, with the spec's
// index and its result as each run finishes; when it throws, no further run
// starts and RunBatch rethrows. Output files are written atomically. Throws
// on I/O errors.
std::vector<EpisodeResult> RunBatch(
    const std::vector<RunSpec>& specs, int jobs,
    BatchProgress* progress = nullptr,
    const std::function<void(size_t, const EpisodeResult&)>& on_done = {});

// Runs one spec on the calling thread (used by RunBatch and `rfptbench run`).
EpisodeResult RunOne(const RunSpec& spec,
                     std::atomic<long>* cycles_done = nullptr);

// The controller of `spec` for its scenario's plant, gains and Θ̂_0; throws
// std::invalid_argument for an unknown name or an invalid gain.
std::unique_ptr<Controller> MakeController(const Scenario& scenario,
                                           std::string_view controller);

}  // namespace rfpt
