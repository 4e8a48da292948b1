// Method §10's aggregates of a sweep store as JSON, CSV and Markdown.
#include "sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "control/registry.h"
#include "io/json.h"
#include "io/report.h"
#include "io/text.h"
#include "sim/stop.h"
#include "sweep/stats.h"
#include "util/format.h"

namespace rfpt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct MetricStats {
  long n = 0;
  double median, iqm, mean, mean_lo, mean_hi, cvar;
};

struct Improvement {
  long pairs = 0;
  double p, lo, hi;
};

struct Group {
  long cell = 0;
  std::string controller;
  std::vector<const StoreRun*> runs;
  long diverged = 0;
  std::vector<MetricStats> metrics;      // one per chosen metric
  std::vector<Improvement> vs_baseline;  // one per chosen metric
};

// Sci3, or "-" for a missing value (NaN; an infinity prints as inf).
std::string Sci3Cell(double v) { return std::isnan(v) ? "-" : Sci3(v); }

std::string Fixed2(double v) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

std::string ValueText(const StoreValue& v) {
  if (const double* d = std::get_if<double>(&v)) return Short(*d);
  return std::get<std::string>(v);
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// A run's value of metric `m` for the statistics: NaN when it has none.
double MetricOf(const StoreRun& r, size_t m) {
  return r.status == "finished" ? r.metrics[m] : std::nan("");
}

}  // namespace

SweepReport MakeSweepReport(const SweepStore& store,
                            const SweepReportOptions& options) {
  const StoreHeader& h = store.header();
  const std::vector<std::string> names = MetricNames();
  std::vector<size_t> chosen;
  for (const std::string& m : options.metrics) {
    const size_t index = MetricIndex(m);
    if (std::find(chosen.begin(), chosen.end(), index) != chosen.end())
      throw std::invalid_argument("metric \"" + m + "\" is chosen twice");
    chosen.push_back(index);
  }
  if (chosen.empty()) throw std::invalid_argument("no metrics chosen");
  store.CheckColumns(options.metrics);

  const std::vector<StoreRun> runs = store.Runs();
  // Groups in (cell, registry order of the controllers).
  std::map<std::pair<long, int>, Group> groups;
  std::map<long, const StoreRun*> cell_example;
  auto rank = [](const std::string& controller) {
    const auto all = AllControllers();
    for (size_t i = 0; i < all.size(); ++i) {
      if (all[i]->name == controller) return static_cast<int>(i);
    }
    return static_cast<int>(all.size());
  };
  std::vector<std::string> controllers;
  for (const StoreRun& r : runs) {
    Group& g = groups[{r.cell, rank(r.controller)}];
    g.cell = r.cell;
    g.controller = r.controller;
    g.runs.push_back(&r);
    if (r.status != "finished") ++g.diverged;
    cell_example.emplace(r.cell, &r);
    if (std::find(controllers.begin(), controllers.end(), r.controller) ==
        controllers.end())
      controllers.push_back(r.controller);
  }
  std::sort(controllers.begin(), controllers.end(),
            [&](const std::string& a, const std::string& b) {
              return rank(a) < rank(b);
            });
  const bool has_baseline = std::find(controllers.begin(), controllers.end(),
                                      options.baseline) != controllers.end();
  if (!runs.empty() && !has_baseline) {
    std::string list;
    for (const std::string& c : controllers)
      list += (list.empty() ? "" : ", ") + c;
    throw std::invalid_argument("baseline \"" + options.baseline +
                                "\" has no runs in " + store.file().string() +
                                " (its controllers: " + list + ")");
  }

  for (auto& [key, g] : groups) {
    ThrowIfStopRequested();  // the bootstraps take time on a large store
    for (const size_t m : chosen) {
      std::vector<double> sample;
      for (const StoreRun* r : g.runs) {
        const double v = MetricOf(*r, m);
        if (std::isfinite(v)) sample.push_back(v);
      }
      MetricStats s;
      s.n = static_cast<long>(sample.size());
      s.median = Median(sample);
      s.iqm = InterquartileMean(sample);
      s.mean = Mean(sample);
      const std::string stream = "bootstrap:" + std::to_string(g.cell) + ":" +
                                 g.controller + ":" + names[m];
      std::tie(s.mean_lo, s.mean_hi) = BootstrapMeanInterval(
          sample, kBootstrapResamples, kBootstrapSeed, stream);
      s.cvar = ConditionalValueAtRisk(sample, 0.9);
      g.metrics.push_back(s);

      // Paired by replicate with the baseline's runs of the cell.
      Improvement imp{0, std::nan(""), std::nan(""), std::nan("")};
      const auto base = groups.find({g.cell, rank(options.baseline)});
      if (has_baseline && g.controller != options.baseline &&
          base != groups.end()) {
        std::map<long, double> baseline_by_replicate;
        for (const StoreRun* r : base->second.runs) {
          baseline_by_replicate[r->replicate] =
              r->status == "finished" ? r->metrics[m] : kInf;
        }
        std::vector<double> a, b;
        for (const StoreRun* r : g.runs) {
          const auto it = baseline_by_replicate.find(r->replicate);
          if (it == baseline_by_replicate.end()) continue;
          const double x = r->status == "finished" ? r->metrics[m] : kInf;
          if (std::isnan(x) || std::isnan(it->second)) continue;
          a.push_back(x);
          b.push_back(it->second);
        }
        imp.pairs = static_cast<long>(a.size());
        imp.p = ProbabilityOfImprovement(a, b);
        std::tie(imp.lo, imp.hi) = BootstrapImprovementInterval(
            a, b, kBootstrapResamples, kBootstrapSeed,
            "improvement:" + std::to_string(g.cell) + ":" + g.controller + ":" +
                names[m]);
      }
      g.vs_baseline.push_back(imp);
    }
  }

  SweepReport report;
  report.runs_found = static_cast<long>(runs.size());
  report.runs_expected = h.runs_expected;

  // JSON.
  JsonWriter w;
  w.BeginObject();
  w.Key("name").Value(h.name);
  w.Key("store").Value(store.file().string());
  w.Key("tool_version").Value(h.tool_version);
  w.Key("runs_found").Value(report.runs_found);
  w.Key("runs_expected").Value(report.runs_expected);
  w.Key("baseline").Value(options.baseline);
  w.Key("bootstrap_resamples").Value(static_cast<long>(kBootstrapResamples));
  w.Key("metrics").BeginArray();
  for (const size_t m : chosen) w.Value(names[m]);
  w.EndArray();
  w.Key("axes").BeginArray();
  for (const std::string& k : h.axis_keys) w.Value(k);
  w.EndArray();
  w.Key("controllers").BeginArray();
  for (const std::string& c : controllers) w.Value(c);
  w.EndArray();
  w.Key("spec").Raw(h.spec_json);
  w.Key("groups").BeginArray();
  for (const auto& [key, g] : groups) {
    w.BeginObject();
    w.Key("cell").Value(g.cell);
    w.Key("axis_values").BeginArray();
    for (const StoreValue& v : cell_example.at(g.cell)->axis_values) {
      if (const double* d = std::get_if<double>(&v)) {
        w.Value(*d);
      } else {
        w.Value(std::get<std::string>(v));
      }
    }
    w.EndArray();
    w.Key("controller").Value(g.controller);
    w.Key("runs").Value(static_cast<long>(g.runs.size()));
    w.Key("diverged").Value(g.diverged);
    w.Key("divergence_rate")
        .Value(static_cast<double>(g.diverged) /
               static_cast<double>(g.runs.size()));
    w.Key("metrics").BeginObject();
    for (size_t i = 0; i < chosen.size(); ++i) {
      const MetricStats& s = g.metrics[i];
      const Improvement& imp = g.vs_baseline[i];
      w.Key(names[chosen[i]]).BeginObject();
      w.Key("n").Value(s.n);
      w.Key("median").Value(s.median);
      w.Key("iqm").Value(s.iqm);
      w.Key("mean").Value(s.mean);
      w.Key("mean_ci95").BeginArray().Value(s.mean_lo).Value(s.mean_hi);
      w.EndArray();
      w.Key("cvar90").Value(s.cvar);
      w.Key("p_improvement").Value(imp.p);
      w.Key("p_improvement_ci95").BeginArray().Value(imp.lo).Value(imp.hi);
      w.EndArray();
      w.Key("pairs").Value(imp.pairs);
      w.EndObject();
    }
    w.EndObject();
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  report.json = w.str();

  // CSV: one row per (cell, controller, metric).
  std::string& csv = report.csv;
  csv = "cell";
  for (const std::string& k : h.axis_keys) csv += "," + CsvField(k);
  csv +=
      ",controller,metric,runs,diverged,divergence_rate,n,median,iqm,mean,"
      "mean_ci95_lo,mean_ci95_hi,cvar90,p_improvement,p_improvement_ci95_lo,"
      "p_improvement_ci95_hi\n";
  auto num = [](double v) {
    return std::isnan(v) ? std::string() : Short(v, 17);
  };
  for (const auto& [key, g] : groups) {
    for (size_t i = 0; i < chosen.size(); ++i) {
      const MetricStats& s = g.metrics[i];
      const Improvement& imp = g.vs_baseline[i];
      csv += std::to_string(g.cell);
      for (const StoreValue& v : cell_example.at(g.cell)->axis_values)
        csv += "," + CsvField(ValueText(v));
      csv += "," + g.controller + "," + names[chosen[i]] + "," +
             std::to_string(g.runs.size()) + "," + std::to_string(g.diverged) +
             "," +
             num(static_cast<double>(g.diverged) /
                 static_cast<double>(g.runs.size())) +
             "," + std::to_string(s.n) + "," + num(s.median) + "," +
             num(s.iqm) + "," + num(s.mean) + "," + num(s.mean_lo) + "," +
             num(s.mean_hi) + "," + num(s.cvar) + "," + num(imp.p) + "," +
             num(imp.lo) + "," + num(imp.hi) + "\n";
    }
  }

  // Markdown: a table per metric, cells × controllers; then P(improvement)
  // on the first metric.
  std::string& md = report.markdown;
  md = "# Sweep " + h.name + "\n\n";
  md += std::to_string(report.runs_found) + " of " +
        std::to_string(report.runs_expected) + " runs in `" +
        store.file().filename().string() + "`" +
        (report.runs_found < report.runs_expected ? " (incomplete)" : "") +
        ". Per cell and controller over its replicates: the median of the "
        "runs that finished, the mean with its 95 % bootstrap interval, and "
        "the share that diverged.\n";
  auto header = [&](const std::string& first_extra) {
    std::string row = "|", rule = "|";
    for (const std::string& k : h.axis_keys) {
      row += " " + MarkdownCell(k) + " |";
      rule += "---|";
    }
    if (h.axis_keys.empty()) {
      row += " cell |";
      rule += "---|";
    }
    for (const std::string& c : controllers) {
      if (c == first_extra) continue;
      row += " " + MarkdownCell(c) + " |";
      rule += "---:|";
    }
    return row + "\n" + rule + "\n";
  };
  std::map<long, std::map<std::string, const Group*>> by_cell;
  for (const auto& [key, g] : groups) by_cell[g.cell][g.controller] = &g;
  auto axis_cells = [&](long cell) {
    std::string row = "|";
    for (const StoreValue& v : cell_example.at(cell)->axis_values)
      row += " " + MarkdownCell(ValueText(v)) + " |";
    if (h.axis_keys.empty()) row += " " + std::to_string(cell) + " |";
    return row;
  };
  for (size_t i = 0; i < chosen.size(); ++i) {
    md += "\n## " + names[chosen[i]] +
          ": median; mean [95 % CI]; diverged\n\n" + header("");
    for (const auto& [cell, row] : by_cell) {
      md += axis_cells(cell);
      for (const std::string& c : controllers) {
        const auto it = row.find(c);
        if (it == row.end()) {
          md += " |";
          continue;
        }
        const Group& g = *it->second;
        const MetricStats& s = g.metrics[i];
        md += " " + Sci3Cell(s.median) + "; " + Sci3Cell(s.mean) + " [" +
              Sci3Cell(s.mean_lo) + ", " + Sci3Cell(s.mean_hi) + "]; " +
              std::to_string(g.diverged) + "/" + std::to_string(g.runs.size()) +
              " |";
      }
      md += "\n";
    }
  }
  if (has_baseline) {
    md += "\n## P(" + names[chosen[0]] + " below " + options.baseline +
          "'s) over paired replicates [95 % CI]\n\n" + header(options.baseline);
    for (const auto& [cell, row] : by_cell) {
      md += axis_cells(cell);
      for (const std::string& c : controllers) {
        if (c == options.baseline) continue;
        const auto it = row.find(c);
        if (it == row.end()) {
          md += " |";
          continue;
        }
        const Improvement& imp = it->second->vs_baseline[0];
        md += " " + Fixed2(imp.p) + " [" + Fixed2(imp.lo) + ", " +
              Fixed2(imp.hi) + "] |";
      }
      md += "\n";
    }
  }
  return report;
}

}  // namespace rfpt
