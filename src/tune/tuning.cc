// The fair tuning experiment: search, held-out runs, every run through the
// evaluator.
#include "tune/tuning.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "experiment/evaluate.h"
#include "experiment/run_id.h"
#include "io/atomic_file.h"
#include "io/report.h"
#include "io/scenario_file.h"
#include "io/toml_parse.h"
#include "sweep/run_sweep.h"
#include "sweep/stats.h"
#include "util/format.h"

namespace rfpt {
namespace {

GainOverrides AsOverrides(const std::vector<TuneDimension>& dims,
                          const std::vector<double>& gains) {
  GainOverrides o;
  for (size_t i = 0; i < dims.size(); ++i) o[dims[i].name] = gains[i];
  return o;
}

size_t IndexOfMetric(const std::string& name) {
  const std::vector<std::string> names = MetricNames();
  return static_cast<size_t>(std::find(names.begin(), names.end(), name) -
                             names.begin());
}

}  // namespace

std::vector<TuneDimension> DimensionsOf(const ControllerDefinition& controller,
                                        const Scenario& scenario) {
  const GainValues start = scenario.GainsFor(controller.name);
  std::vector<TuneDimension> dims;
  for (const GainSpec& spec : controller.gains) {
    if (!spec.tunable) continue;
    dims.push_back(
        {spec.name, spec.tune_min, spec.tune_max, spec.log_scale,
         std::clamp(start[spec.name], spec.tune_min, spec.tune_max)});
  }
  return dims;
}

std::string GainsText(const GainOverrides& gains) {
  std::string t;
  for (const auto& [name, value] : gains)
    t += (t.empty() ? "" : ",") + name + "=" + Short(value, 17);
  return t;
}

TuningRuns::TuningRuns(SweepStore& store)
    : store_(store),
      rms_index_(IndexOfMetric("rms_e")),
      next_index_(static_cast<long>(store_.RunIds().size())),
      stored_at_start_(next_index_) {}

std::vector<double> TuningRuns::Values(
    const std::vector<const Scenario*>& bases, const std::string& controller,
    const GainOverrides& gains, uint64_t first, int replicates, int jobs) {
  std::vector<Scenario> runs;
  std::vector<PlannedRun> planned;
  runs.reserve(bases.size() * static_cast<size_t>(replicates));
  // The gains as the scenario overrides they are, so that the run's identity
  // is the scenario's text with them (a path is its file, always).
  std::vector<ScenarioOverride> overrides;
  for (const auto& [name, value] : gains)
    overrides.push_back({"gains." + controller + "." + name, Short(value, 17)});
  for (const Scenario* base : bases) {
    auto model = model_bytes_.find(base->plant->path());
    if (model == model_bytes_.end()) {
      model = model_bytes_
                  .emplace(base->plant->path(),
                           ReadTextFile(base->plant->path(), "model"))
                  .first;
    }
    const RunIdHasher hasher(ResolvedScenarioText(base->source, overrides),
                             model->second);
    for (int r = 0; r < replicates; ++r) {
      Scenario& s = runs.emplace_back(*base);
      for (const auto& [name, value] : gains)
        s.controller_gains[controller][name] = value;
      s.replicate = first + static_cast<uint64_t>(r);
      planned.push_back({hasher.Id(s.duration, controller, s.seed, s.replicate),
                         controller, &s, planned.size()});
    }
  }
  StoreLedger ledger(store_, [&](const PlannedRun& p, const EpisodeResult& r) {
    StoreRun row = StoreRowOf(p.id, controller, *p.scenario, r);
    row.run_index = next_index_++;
    row.axis_values = {p.scenario->name, GainsText(gains)};
    return row;
  });
  EvaluateOptions options;
  options.jobs = jobs;
  std::vector<RunOutcome> outcomes;
  reused_ += Evaluate(planned, ledger, options, &outcomes).reused;
  std::vector<double> values;
  values.reserve(outcomes.size());
  for (const RunOutcome& o : outcomes)
    values.push_back(o.diverged ? kDivergedObjective : o.metrics[rms_index_]);
  return values;
}

std::vector<ControllerReport> RunTuning(
    const TuningPlan& plan, TuningRuns& runs,
    const std::function<void(const ControllerReport&)>& on_done,
    const std::function<void(const std::string&)>& on_skipped) {
  std::vector<const Scenario*> train, evaluate;
  for (const Scenario& s : plan.train) train.push_back(&s);
  for (const Scenario& s : plan.evaluate) evaluate.push_back(&s);
  std::vector<ControllerReport> reports;
  for (const std::string& name : plan.controllers) {
    const auto start = std::chrono::steady_clock::now();
    ControllerReport r;
    r.controller = name;
    r.dims = DimensionsOf(ControllerNamed(name), plan.train.front());
    if (r.dims.empty()) {
      if (on_skipped) on_skipped(name);
      continue;
    }
    const TuneSettings settings{plan.budget, plan.seed};
    const TuneResult result =
        Tune(r.dims, settings, [&](const std::vector<double>& gains) {
          return Mean(runs.Values(train, name, AsOverrides(r.dims, gains), 0,
                                  plan.replicates, plan.jobs));
        });
    r.tuned_gains = result.evaluations[result.best].gains;
    r.train_tuned = result.evaluations[result.best].objective;
    r.train_default = result.evaluations.front().objective;  // the start
    r.best_so_far = result.best_so_far;
    std::vector<double> defaults;
    for (const TuneDimension& d : r.dims) defaults.push_back(d.start);
    for (const Scenario* s : evaluate) {
      Comparison c{s->name, {}, {}};
      c.by_default =
          runs.Values({s}, name, AsOverrides(r.dims, defaults),
                      kHeldOutFirstReplicate, plan.held_out, plan.jobs);
      c.tuned = runs.Values({s}, name, AsOverrides(r.dims, r.tuned_gains),
                            kHeldOutFirstReplicate, plan.held_out, plan.jobs);
      r.held_out.push_back(std::move(c));
    }
    r.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    if (on_done) on_done(r);
    reports.push_back(std::move(r));
  }
  return reports;
}

}  // namespace rfpt
