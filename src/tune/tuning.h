// The fair tuning experiment (method §11): each controller's tunable gains
// searched with the same budget (tune/tuner.h) on the training replicates of
// the training scenarios, then default and tuned gains run on held-out
// replicates of every report scenario. Every run goes through the one
// evaluator (experiment/evaluate.h) into a resumable store under the one run
// identity (experiment/run_id.h): a killed tuning, run again, reads back the
// runs it had finished and so follows the same search; an edited scenario
// file is a new run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "control/registry.h"
#include "sim/scenario.h"
#include "sweep/store.h"
#include "tune/objective.h"
#include "tune/tuner.h"

namespace rfpt {

// The held-out replicates: indices the search never uses.
inline constexpr uint64_t kHeldOutFirstReplicate = 1000;

struct TuningPlan {
  std::vector<std::string> controllers;
  // Loaded from their files (Scenario::source), each shortened as asked; the
  // report's scenarios start with the training ones.
  std::vector<Scenario> train;
  std::vector<Scenario> evaluate;
  Objective objective;  // method §10.2; rms_e is §11's
  int budget = 60;
  int replicates = 3;
  int held_out = 3;
  uint64_t seed = 0;
  int jobs = 1;
  std::string command;  // the command line, for the reports' headers
};

// The gains of `controller` as the search sees them: each tunable gain it
// declares, from the training scenario's value (clamped into the interval).
std::vector<TuneDimension> DimensionsOf(const ControllerDefinition& controller,
                                        const Scenario& scenario);

// Default against tuned gains on the held-out replicates of one scenario,
// per replicate.
struct Comparison {
  std::string scenario;
  std::vector<double> by_default, tuned;  // rms_e, a diverged run as 1 m
  std::vector<double> objective_default, objective_tuned;  // plan.objective
  std::vector<RunOutcome> default_runs, tuned_runs;        // every metric
};

struct ControllerReport {
  std::string controller;
  std::vector<TuneDimension> dims;
  std::vector<double> tuned_gains;
  double train_default = 0, train_tuned = 0;
  std::vector<double> best_so_far;
  std::vector<Comparison> held_out;
  double seconds = 0;
};

// The tuning's runs in its store (the sweep store, axes "scenario" and
// "gains").
class TuningRuns {
 public:
  explicit TuningRuns(SweepStore& store);

  // The outcomes of `controller` with `gains` (name → value) on
  // `replicates` replicates (from `first`) of each scenario, in the order
  // scenario, replicate. Runs already in the store are read back.
  std::vector<RunOutcome> Outcomes(const std::vector<const Scenario*>& bases,
                                   const std::string& controller,
                                   const GainOverrides& gains, uint64_t first,
                                   int replicates, int jobs);

  long reused() const { return reused_; }
  long stored_at_start() const { return stored_at_start_; }

 private:
  SweepStore& store_;
  long next_index_;
  long stored_at_start_;
  long reused_ = 0;
  std::map<std::filesystem::path, std::string> model_bytes_;
};

// "name=value,…" with every value to 17 digits: the store's `gains` column.
std::string GainsText(const GainOverrides& gains);

// Tunes every controller of `plan` in turn (one without a tunable gain is
// skipped, with `on_skipped`), calling `on_done` with each report as it is
// complete. Throws what the evaluator throws (Interrupted on a signal).
std::vector<ControllerReport> RunTuning(
    const TuningPlan& plan, TuningRuns& runs,
    const std::function<void(const ControllerReport&)>& on_done,
    const std::function<void(const std::string&)>& on_skipped);

}  // namespace rfpt
