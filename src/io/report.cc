// Summaries of episodes: JSON, CSV and Markdown.
#include "io/report.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <map>
#include <stdexcept>

#include "io/json.h"
#include "io/metadata.h"
#include "io/text.h"
#include "util/format.h"

namespace rfpt {
namespace {

std::string Format(const char* fmt, double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

// Sci3, or "-" for a value that is not finite.
std::string Sci3OrDash(double v) { return std::isfinite(v) ? Sci3(v) : "-"; }

struct MetricField {
  const char* key;
  double Metrics::*member;
};

constexpr MetricField kMetricFields[] = {
    {"rms_e", &Metrics::rms_e},
    {"max_e", &Metrics::max_e},
    {"rms_e_early", &Metrics::rms_e_early},
    {"rms_e_late", &Metrics::rms_e_late},
    {"rms_e_window", &Metrics::rms_e_window},
    {"rms_def_early", &Metrics::rms_def_early},
    {"rms_def_late", &Metrics::rms_def_late},
    {"rms_F", &Metrics::rms_F},
    {"theta_err", &Metrics::theta_err},
    {"iae", &Metrics::iae},
    {"ise", &Metrics::ise},
    {"itae", &Metrics::itae},
    {"effort", &Metrics::effort},
    {"tv_F", &Metrics::tv_F},
    {"sat_fraction", &Metrics::sat_fraction},
    {"model_err", &Metrics::model_err},
};

}  // namespace

std::vector<std::string> MetricNames() {
  std::vector<std::string> names;
  for (const MetricField& f : kMetricFields) names.emplace_back(f.key);
  return names;
}

size_t MetricIndex(std::string_view name) {
  for (size_t i = 0; i < std::size(kMetricFields); ++i) {
    if (kMetricFields[i].key == name) return i;
  }
  std::string known;
  for (const MetricField& f : kMetricFields)
    known += (known.empty() ? "" : ", ") + std::string(f.key);
  throw std::invalid_argument("unknown metric \"" + std::string(name) +
                              "\" (known: " + known + ")");
}

std::vector<double> MetricValues(const Metrics& m) {
  std::vector<double> values;
  for (const MetricField& f : kMetricFields) values.push_back(m.*(f.member));
  return values;
}

void WriteRunJson(JsonWriter& w, const EpisodeResult& r) {
  w.BeginObject();
  w.Key("controller").Value(r.controller);
  w.Key("scenario").Value(r.scenario);
  w.Key("plant").Value(r.plant);
  w.Key("seed").Value(static_cast<long>(r.seed));
  w.Key("replicate").Value(static_cast<long>(r.replicate));
  w.Key("duration_s").Value(r.duration);
  w.Key("cycles").Value(r.cycles);
  w.Key("cycles_run").Value(r.cycles_run);
  w.Key("diverged_at");
  if (r.diverged_at) {
    w.Value(*r.diverged_at);
  } else {
    w.Null();
  }
  for (const MetricField& f : kMetricFields)
    w.Key(f.key).Value(r.metrics.*(f.member));
  w.Key("theta").NumberArray(r.metrics.theta);
  w.Key("timing").BeginObject();
  w.Key("wall_s").Value(r.timing.wall_s);
  w.Key("ns_per_step").Value(r.timing.ns_per_step);
  w.Key("realtime_factor").Value(r.timing.realtime_factor);
  w.EndObject();
  w.EndObject();
}

std::string RunSummaryJson(const EpisodeResult& r) {
  JsonWriter w;
  WriteRunJson(w, r);
  return w.str();
}

std::string CompareSummaryJson(const std::vector<EpisodeResult>& runs,
                               std::span<const Scenario> scenarios) {
  JsonWriter w;
  w.BeginObject();
  w.Key("controllers");
  WriteControllerNames(w);
  w.Key("plants").BeginArray();
  // One entry per model file, of its plant as the file states it when a
  // scenario uses it so (a scaled plant only when none does).
  std::vector<std::string> models;
  for (const bool scaled : {false, true}) {
    for (const Scenario& s : scenarios) {
      const std::string model = s.plant->path().string();
      if (s.plant->scale().empty() == scaled ||
          std::find(models.begin(), models.end(), model) != models.end()) {
        continue;
      }
      models.push_back(model);
      w.BeginObject();
      WritePlantFields(w, *s.plant);
      w.EndObject();
    }
  }
  w.EndArray();
  w.Key("scenarios").BeginArray();
  for (const Scenario& s : scenarios) WriteScenarioJson(w, s);
  w.EndArray();
  w.Key("runs").BeginArray();
  for (const EpisodeResult& r : runs) WriteRunJson(w, r);
  w.EndArray().EndObject();
  return w.str();
}

std::string CompareSummaryCsv(const std::vector<EpisodeResult>& runs) {
  size_t params = 0;  // the widest Θ of the runs; shorter rows stay empty
  for (const EpisodeResult& r : runs) {
    params = std::max(params, r.metrics.theta.size());
  }
  std::string out =
      "controller,scenario,plant,duration_s,cycles,cycles_run,diverged_at";
  for (const MetricField& f : kMetricFields) out += std::string(",") + f.key;
  for (size_t i = 1; i <= params; ++i) out += ",theta_" + std::to_string(i);
  out += ",wall_s,ns_per_step,realtime_factor\n";
  auto num = [](double v) {
    return std::isfinite(v) ? Format("%.17g", v) : std::string();
  };
  for (const EpisodeResult& r : runs) {
    out += r.controller + "," + r.scenario + "," + r.plant + "," +
           num(r.duration) + "," + std::to_string(r.cycles) + "," +
           std::to_string(r.cycles_run) + "," +
           (r.diverged_at ? num(*r.diverged_at) : "");
    for (const MetricField& f : kMetricFields)
      out += "," + num(r.metrics.*(f.member));
    for (size_t i = 0; i < params; ++i) {
      out += "," + (i < r.metrics.theta.size() ? num(r.metrics.theta[i]) : "");
    }
    out += "," + num(r.timing.wall_s) + "," + num(r.timing.ns_per_step) + "," +
           num(r.timing.realtime_factor) + "\n";
  }
  return out;
}

namespace {

// A window's bound in a label: "2", "0.5", "1e+03".
std::string Bound(double t) { return Format("%g", t); }

}  // namespace

std::string CompareTable(const std::vector<EpisodeResult>& runs, bool markdown,
                         std::span<const Scenario> scenario_files) {
  // Row and column order as the runs came (controllers, then scenarios, first
  // seen first).
  std::vector<std::string> controllers, scenarios;
  std::map<std::pair<std::string, std::string>, const EpisodeResult*> cell;
  std::map<std::string, std::string> unit_of;  // scenario → its position unit
  for (const EpisodeResult& r : runs) {
    if (std::find(controllers.begin(), controllers.end(), r.controller) ==
        controllers.end()) {
      controllers.push_back(r.controller);
    }
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) ==
        scenarios.end()) {
      scenarios.push_back(r.scenario);
    }
    cell[{r.controller, r.scenario}] = &r;
    unit_of.emplace(r.scenario, r.position_unit);
  }
  // The column heads of one scenario, in its plant's unit of position and
  // with its own window.
  auto sub_of = [&unit_of, scenario_files](const std::string& scenario) {
    MetricWindows w;
    for (const Scenario& s : scenario_files) {
      if (s.name == scenario) w = s.windows;
    }
    const std::string u = " [" + unit_of[scenario] + "]";
    return std::vector<std::string>{"RMS‖e‖" + u,
                                    "max|e|" + u,
                                    "RMS‖e‖ " + Bound(w.window_start) + "–" +
                                        Bound(w.window_end) + " s" + u,
                                    "‖Θ̂−Θ‖",
                                    "model_err",
                                    "ns/step"};
  };
  const size_t columns = sub_of(scenarios.empty() ? "" : scenarios[0]).size();
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"controller"};
  std::vector<std::string> short_header = {"controller"};
  for (const std::string& s : scenarios) {
    for (const std::string& c : sub_of(s)) {
      header.push_back(s + " " + c);
      short_header.push_back(c);
    }
  }
  for (const std::string& c : controllers) {
    std::vector<std::string> row = {c};
    for (const std::string& s : scenarios) {
      const auto it = cell.find({c, s});
      if (it == cell.end()) {
        row.insert(row.end(), columns, "");
        continue;
      }
      const EpisodeResult& r = *it->second;
      if (r.diverged_at) {
        row.push_back(Format("DIVERGED at t = %.4f s", *r.diverged_at));
        row.insert(row.end(), columns - 1, "-");
        continue;
      }
      row.push_back(Sci3OrDash(r.metrics.rms_e));
      row.push_back(Sci3OrDash(r.metrics.max_e));
      row.push_back(Sci3OrDash(r.metrics.rms_e_window));
      row.push_back(Format("%.3f", r.metrics.theta_err));
      row.push_back(Format("%.3f", r.metrics.model_err));
      row.push_back(Format("%.0f", r.timing.ns_per_step));
    }
    rows.push_back(row);
  }

  std::string out;
  if (markdown) {
    auto line = [&](const std::vector<std::string>& cells) {
      out += "|";
      for (const std::string& c : cells) out += " " + MarkdownCell(c) + " |";
      out += "\n";
    };
    line(header);
    out += "|---|";
    for (size_t i = 1; i < header.size(); ++i) out += "---:|";
    out += "\n";
    for (const auto& row : rows) line(row);
    return out;
  }
  // Plain text: a scenario line above its group of columns.
  auto pad = [](const std::string& s, size_t w, bool left) {
    return left ? PadRight(s, w) : PadLeft(s, w);
  };
  std::vector<size_t> widths(header.size(), 0);
  for (size_t i = 0; i < header.size(); ++i)
    widths[i] = DisplayWidth(short_header[i]);
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i)
      widths[i] = std::max(widths[i], DisplayWidth(row[i]));
  }
  std::string group = pad("", widths[0], true);
  for (size_t k = 0; k < scenarios.size(); ++k) {
    size_t w = 0;
    for (size_t i = 0; i < columns; ++i) w += widths[1 + k * columns + i] + 2;
    group += "  " + pad("── " + scenarios[k] + " ", w - 2, true);
  }
  out += group + "\n";
  auto line = [&](const std::vector<std::string>& cells) {
    std::string l;
    for (size_t i = 0; i < cells.size(); ++i) {
      l += (i == 0 ? "" : "  ") + pad(cells[i], widths[i], i == 0);
    }
    out += l + "\n";
  };
  line(short_header);
  for (const auto& row : rows) line(row);
  return out;
}

std::string RunSummaryText(const EpisodeResult& r, const MetricWindows& w) {
  std::string out = r.controller + " on " + r.scenario + ": " +
                    std::to_string(r.cycles_run) + " of " +
                    std::to_string(r.cycles) + " cycles";
  if (r.diverged_at) {
    out += Format(", DIVERGED at t = %.4f s", *r.diverged_at) + " (" +
           r.diverged_reason + ")";
  }
  out += "\n";
  const Metrics& m = r.metrics;
  // In the plant's units (its first axis', as compare's table): m and N on
  // slides, rad and N m on hinges.
  const std::string u = " " + r.position_unit;
  const std::string acc = u + "/s²";
  const std::string force = r.position_unit == "rad" ? " N m" : " N";
  out += "  rms_e          " + Sci3OrDash(m.rms_e) + u + "\n";
  out += "  max_e          " + Sci3OrDash(m.max_e) + u + "\n";
  const std::string early = "t < " + Bound(w.early_end) + " s";
  out += "  rms_e_early    " + Sci3OrDash(m.rms_e_early) + u + "    (" + early +
         ")\n";
  out += "  rms_e_late     " + Sci3OrDash(m.rms_e_late) + u + "    (last " +
         Bound(100 * w.late_fraction) + " %)\n";
  out += "  rms_e_window   " + Sci3OrDash(m.rms_e_window) + u + "    (" +
         Bound(w.window_start) + " ≤ t < " + Bound(w.window_end) + " s)\n";
  out += "  rms_def_early  " + Sci3OrDash(m.rms_def_early) + acc +
         " (RMS ‖r − r_d‖, " + early + ")\n";
  out += "  rms_def_late   " + Sci3OrDash(m.rms_def_late) + acc + " (last " +
         Bound(w.def_late_span) + " s)\n";
  out += "  rms_F          " + Format("%.3f", m.rms_F) + force + "\n";
  out += "  theta_err      " + Format("%.4f", m.theta_err) +
         "      (‖Θ̂_end − Θ_true‖)\n";
  out += "  model_err      " + Format("%.4f", m.model_err) +
         "      (RMS ‖Y(Θ̂ − Θ_true)‖ / RMS ‖Y Θ_true‖ along the run)\n";
  out += "  wall           " + Format("%.3f", r.timing.wall_s) + " s, " +
         Format("%.0f", r.timing.ns_per_step) + " ns/step, " +
         Format("%.1f", r.timing.realtime_factor) + "× real time\n";
  return out;
}

}  // namespace rfpt
