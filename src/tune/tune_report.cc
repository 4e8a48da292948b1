// A tuning's gain files and its JSON and Markdown reports.
#include "tune/tune_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/json.h"
#include "io/report.h"
#include "sweep/stats.h"
#include "util/format.h"

namespace rfpt {
namespace {

long DivergedCount(const std::vector<RunOutcome>& runs) {
  return static_cast<long>(
      std::count_if(runs.begin(), runs.end(),
                    [](const RunOutcome& o) { return o.diverged; }));
}

// The mean of metric `name` over the finished runs (NaN when none finished).
double FinishedMean(const std::vector<RunOutcome>& runs,
                    const std::string& name) {
  const size_t i = MetricIndex(name);
  std::vector<double> v;
  for (const RunOutcome& o : runs)
    if (!o.diverged) v.push_back(o.metrics.at(i));
  return v.empty() ? std::nan("") : Mean(v);
}

void WriteInterval(JsonWriter& w, const std::vector<double>& v,
                   const std::vector<RunOutcome>& runs,
                   const std::string& stream) {
  const auto [lo, hi] =
      BootstrapMeanInterval(v, kBootstrapResamples, kBootstrapSeed, stream);
  w.BeginObject();
  w.Key("mean").Value(Mean(v));
  w.Key("ci95").BeginArray().Value(lo).Value(hi).EndArray();
  w.Key("median").Value(Median(v));
  w.Key("diverged").Value(DivergedCount(runs));
  w.Key("runs").Value(static_cast<long>(v.size()));
  w.EndObject();
}

std::string MeanWithInterval(const std::vector<double>& v,
                             const std::string& stream) {
  const auto [lo, hi] =
      BootstrapMeanInterval(v, kBootstrapResamples, kBootstrapSeed, stream);
  return Sci3(Mean(v)) + " [" + Sci3(lo) + ", " + Sci3(hi) + "]";
}

// The mean, or "undefined" when a value is (a diverged run's penalty with
// every default run diverged too).
std::string MeanOrUndefined(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return "undefined";
  return Sci3(Mean(v));
}

// "mean rms_e", or the lqr formula with its ρ, as the reports say it.
std::string ObjectiveWords(const Objective& o) {
  if (o.kind == Objective::Kind::kRmsE) return "mean rms_e";
  return "mean of ise/T + rho * effort/T (rho = " + FloatToml(o.rho) +
         " m²/N²)";
}

}  // namespace

std::string GainsToml(const ControllerReport& r, const TuningPlan& plan) {
  const bool lqr = plan.objective.kind == Objective::Kind::kLqr;
  std::string t =
      "# Tuned gains of " + r.controller + " (method §11" +
      (lqr ? ", objective §10.2" : "") +
      "), loadable with `compare --gains DIR`.\n# Made by: " + plan.command +
      "\n# Objective, " + ObjectiveWords(plan.objective) +
      " over the training runs: default " + Sci3(r.train_default) + ", tuned " +
      Sci3(r.train_tuned) + "\n[gains." + r.controller + "]\n";
  for (size_t i = 0; i < r.dims.size(); ++i)
    t += r.dims[i].name + " = " + Short(r.tuned_gains[i], 17) + "\n";
  return t;
}

std::string TuningReportJson(const std::vector<ControllerReport>& reports,
                             const TuningPlan& plan) {
  JsonWriter w;
  w.BeginObject();
  w.Key("command").Value(plan.command);
  w.Key("optimiser").Value("NLopt GN_CRS2_LM");
  w.Key("budget").Value(static_cast<long>(plan.budget));
  w.Key("training_replicates").Value(static_cast<long>(plan.replicates));
  w.Key("held_out_replicates").Value(static_cast<long>(plan.held_out));
  w.Key("held_out_first_replicate")
      .Value(static_cast<long>(kHeldOutFirstReplicate));
  if (plan.objective.kind == Objective::Kind::kRmsE)
    w.Key("diverged_counts_as").Value(kDivergedObjective);
  w.Key("objective").BeginObject();
  w.Key("name").Value(plan.objective.name());
  w.Key("formula").Value(plan.objective.Formula());
  if (plan.objective.kind == Objective::Kind::kLqr)
    w.Key("rho").Value(plan.objective.rho);
  w.Key("diverged").Value(plan.objective.DivergedRule());
  w.EndObject();
  w.Key("controllers").BeginArray();
  for (const ControllerReport& r : reports) {
    w.BeginObject();
    w.Key("controller").Value(r.controller);
    w.Key("gains").BeginArray();
    for (size_t i = 0; i < r.dims.size(); ++i) {
      const TuneDimension& d = r.dims[i];
      w.BeginObject();
      w.Key("name").Value(d.name);
      w.Key("interval").BeginArray().Value(d.lo).Value(d.hi).EndArray();
      w.Key("log_scale").Value(d.log_scale);
      w.Key("default").Value(d.start);
      w.Key("tuned").Value(r.tuned_gains[i]);
      w.EndObject();
    }
    w.EndArray();
    w.Key("train_objective")
        .BeginObject()
        .Key("default")
        .Value(r.train_default)
        .Key("tuned")
        .Value(r.train_tuned)
        .EndObject();
    w.Key("best_so_far").BeginArray();
    for (double v : r.best_so_far) w.Value(v);
    w.EndArray();
    w.Key("held_out").BeginArray();
    for (const Comparison& c : r.held_out) {
      w.BeginObject();
      w.Key("scenario").Value(c.scenario);
      w.Key("default");
      WriteInterval(w, c.by_default, c.default_runs,
                    r.controller + ":" + c.scenario + ":d");
      w.Key("tuned");
      WriteInterval(w, c.tuned, c.tuned_runs,
                    r.controller + ":" + c.scenario + ":t");
      // The objective per held-out run (null: undefined, see "objective"),
      // and the finished runs' mean rms_F (the Pareto front's other axis).
      w.Key("objective").BeginObject();
      w.Key("default").BeginArray();
      for (double v : c.objective_default) w.Value(v);
      w.EndArray();
      w.Key("tuned").BeginArray();
      for (double v : c.objective_tuned) w.Value(v);
      w.EndArray();
      w.EndObject();
      w.Key("rms_F")
          .BeginObject()
          .Key("default")
          .Value(FinishedMean(c.default_runs, "rms_F"))
          .Key("tuned")
          .Value(FinishedMean(c.tuned_runs, "rms_F"))
          .EndObject();
      w.EndObject();
    }
    w.EndArray();
    w.Key("wall_s").Value(r.seconds);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string TuningReportMarkdown(const std::vector<ControllerReport>& reports,
                                 const TuningPlan& plan) {
  const bool lqr = plan.objective.kind == Objective::Kind::kLqr;
  std::string md =
      "# Tuned gains (method §11" + std::string(lqr ? ", §10.2" : "") +
      ")\n\n`" + plan.command + "`: NLopt's CRS2 (GN_CRS2_LM), " +
      std::to_string(plan.budget) + " evaluations per controller, each the " +
      ObjectiveWords(plan.objective) + " of " +
      std::to_string(plan.replicates) +
      " training replicates per training scenario (" +
      plan.objective.DivergedRule() +
      "). Objective: " + plan.objective.Formula() + ". Held out: replicates " +
      std::to_string(kHeldOutFirstReplicate) + "–" +
      std::to_string(kHeldOutFirstReplicate + plan.held_out - 1) +
      " of every scenario below; mean rms_e with its 95 % bootstrap interval" +
      (lqr ? ", and the mean objective" : "") + ".\n\n";
  md +=
      "| controller | gains (default → tuned) | train default | train tuned "
      "|\n|---|---|---:|---:|\n";
  for (const ControllerReport& r : reports) {
    std::string g;
    for (size_t i = 0; i < r.dims.size(); ++i) {
      g += (i ? ", " : "") + r.dims[i].name + " " + Short(r.dims[i].start, 3) +
           " → " + Short(r.tuned_gains[i], 3);
    }
    md += "| " + r.controller + " | " + g + " | " + Sci3(r.train_default) +
          " | " + Sci3(r.train_tuned) + " |\n";
  }
  md += lqr ? "\n| controller | scenario | rms_e default | rms_e tuned | "
              "objective default | objective tuned |\n|---|---|---:|---:|---:|"
              "---:|\n"
            : "\n| controller | scenario | default | tuned |\n|---|---|---:|"
              "---:|\n";
  for (const ControllerReport& r : reports) {
    for (const Comparison& c : r.held_out) {
      md += "| " + r.controller + " | " + c.scenario + " | " +
            MeanWithInterval(c.by_default,
                             r.controller + ":" + c.scenario + ":d") +
            " | " +
            MeanWithInterval(c.tuned, r.controller + ":" + c.scenario + ":t");
      if (lqr) {
        md += " | " + MeanOrUndefined(c.objective_default) + " | " +
              MeanOrUndefined(c.objective_tuned);
      }
      md += " |\n";
    }
  }
  return md;
}

}  // namespace rfpt
