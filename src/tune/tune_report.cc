// A tuning's gain files and its JSON and Markdown reports.
#include "tune/tune_report.h"

#include <algorithm>
#include <cstdio>

#include "io/json.h"
#include "sweep/stats.h"
#include "util/format.h"

namespace rfpt {
namespace {

void WriteInterval(JsonWriter& w, const std::vector<double>& v,
                   const std::string& stream) {
  const auto [lo, hi] =
      BootstrapMeanInterval(v, kBootstrapResamples, kBootstrapSeed, stream);
  w.BeginObject();
  w.Key("mean").Value(Mean(v));
  w.Key("ci95").BeginArray().Value(lo).Value(hi).EndArray();
  w.Key("median").Value(Median(v));
  w.Key("diverged")
      .Value(static_cast<long>(
          std::count(v.begin(), v.end(), kDivergedObjective)));
  w.Key("runs").Value(static_cast<long>(v.size()));
  w.EndObject();
}

std::string MeanWithInterval(const std::vector<double>& v,
                             const std::string& stream) {
  const auto [lo, hi] =
      BootstrapMeanInterval(v, kBootstrapResamples, kBootstrapSeed, stream);
  return Sci3(Mean(v)) + " [" + Sci3(lo) + ", " + Sci3(hi) + "]";
}

}  // namespace

std::string GainsToml(const ControllerReport& r, const TuningPlan& plan) {
  std::string t = "# Tuned gains of " + r.controller +
                  " (method §11), loadable with `compare --gains DIR`.\n"
                  "# Made by: " +
                  plan.command +
                  "\n"
                  "# Objective, mean rms_e over the training runs: default " +
                  Sci3(r.train_default) + ", tuned " + Sci3(r.train_tuned) +
                  "\n[gains." + r.controller + "]\n";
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
  w.Key("diverged_counts_as").Value(kDivergedObjective);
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
      WriteInterval(w, c.by_default, r.controller + ":" + c.scenario + ":d");
      w.Key("tuned");
      WriteInterval(w, c.tuned, r.controller + ":" + c.scenario + ":t");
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
  std::string md = "# Tuned gains (method §11)\n\n`" + plan.command +
                   "`: NLopt's CRS2 (GN_CRS2_LM), " +
                   std::to_string(plan.budget) +
                   " evaluations per controller, each the mean rms_e of " +
                   std::to_string(plan.replicates) +
                   " training replicates per training scenario (a diverged "
                   "run counts as 1). Held out: replicates " +
                   std::to_string(kHeldOutFirstReplicate) + "–" +
                   std::to_string(kHeldOutFirstReplicate + plan.held_out - 1) +
                   " of every scenario below; mean rms_e with its 95 % "
                   "bootstrap interval.\n\n";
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
  md += "\n| controller | scenario | default | tuned |\n|---|---|---:|---:|\n";
  for (const ControllerReport& r : reports) {
    for (const Comparison& c : r.held_out) {
      md += "| " + r.controller + " | " + c.scenario + " | " +
            MeanWithInterval(c.by_default,
                             r.controller + ":" + c.scenario + ":d") +
            " | " +
            MeanWithInterval(c.tuned, r.controller + ":" + c.scenario + ":t") +
            " |\n";
    }
  }
  return md;
}

}  // namespace rfpt
