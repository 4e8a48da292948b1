// The fair tuning experiment: search, held-out runs, every run through the
// evaluator.
#include "tune/tuning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

// rms_e per run, a diverged run as method §11's 1 m (the reports' column).
std::vector<double> RmsE(const std::vector<RunOutcome>& runs) {
  return ObjectiveValues(Objective{}, runs, {}, 0, "");
}

// The held-out objective per run; where the penalty of a diverged run is
// undefined (every default run diverged too) it is NaN (null in report.json).
std::vector<double> HeldOutObjective(const Objective& objective,
                                     const std::vector<RunOutcome>& runs,
                                     const std::vector<RunOutcome>& defaults,
                                     double duration, const std::string& what) {
  try {
    return ObjectiveValues(objective, runs, defaults, duration, what);
  } catch (const ObjectiveError&) {
    std::vector<double> v;
    for (const RunOutcome& o : runs) {
      v.push_back(o.diverged ? std::nan("")
                             : objective.OfFinishedRun(o, duration));
    }
    return v;
  }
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
      next_index_(static_cast<long>(store_.RunIds().size())),
      stored_at_start_(next_index_) {}

std::vector<RunOutcome> TuningRuns::Outcomes(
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
  return outcomes;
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
    std::vector<double> starts;
    for (const TuneDimension& d : r.dims) starts.push_back(d.start);
    const GainOverrides start_gains = AsOverrides(r.dims, starts);
    const size_t k = static_cast<size_t>(plan.replicates);
    // Method §10.2's divergence penalty needs the default gains' runs on the
    // same replicates (the search's first point, so they are made once).
    std::vector<std::vector<RunOutcome>> train_defaults(train.size());
    if (plan.objective.needs_defaults()) {
      const std::vector<RunOutcome> outcomes = runs.Outcomes(
          train, name, start_gains, 0, plan.replicates, plan.jobs);
      for (size_t i = 0; i < train.size(); ++i) {
        train_defaults[i].assign(outcomes.begin() + i * k,
                                 outcomes.begin() + (i + 1) * k);
      }
    }
    // Equal weight per training scenario: each has plan.replicates runs.
    // One evaluation's runs go to the evaluator together, scenario-major.
    auto objective_of = [&](const GainOverrides& gains) {
      const std::vector<RunOutcome> outcomes =
          runs.Outcomes(train, name, gains, 0, plan.replicates, plan.jobs);
      std::vector<double> all;
      for (size_t i = 0; i < train.size(); ++i) {
        const std::span<const RunOutcome> mine(outcomes.data() + i * k, k);
        const std::vector<double> v =
            ObjectiveValues(plan.objective, mine, train_defaults[i],
                            train[i]->duration, name + " on " + train[i]->name);
        all.insert(all.end(), v.begin(), v.end());
      }
      return Mean(all);
    };
    const TuneResult result =
        Tune(r.dims, settings, [&](const std::vector<double>& gains) {
          return objective_of(AsOverrides(r.dims, gains));
        });
    r.tuned_gains = result.evaluations[result.best].gains;
    r.train_tuned = result.evaluations[result.best].objective;
    r.train_default = result.evaluations.front().objective;  // the start
    r.best_so_far = result.best_so_far;
    for (const Scenario* s : evaluate) {
      Comparison c{s->name, {}, {}, {}, {}, {}, {}};
      c.default_runs =
          runs.Outcomes({s}, name, start_gains, kHeldOutFirstReplicate,
                        plan.held_out, plan.jobs);
      c.tuned_runs =
          runs.Outcomes({s}, name, AsOverrides(r.dims, r.tuned_gains),
                        kHeldOutFirstReplicate, plan.held_out, plan.jobs);
      c.by_default = RmsE(c.default_runs);
      c.tuned = RmsE(c.tuned_runs);
      const std::string what = name + " on " + s->name + " (held out)";
      c.objective_default = HeldOutObjective(plan.objective, c.default_runs,
                                             c.default_runs, s->duration, what);
      c.objective_tuned = HeldOutObjective(plan.objective, c.tuned_runs,
                                           c.default_runs, s->duration, what);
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
