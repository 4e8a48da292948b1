// Pareto fronts of cost-aware tuning: the ρ list, the points, the reports.
#include "tune/pareto.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "io/json.h"
#include "io/report.h"
#include "sweep/stats.h"
#include "util/format.h"

namespace rfpt {
namespace {

double ParseRho(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw ObjectiveError("--pareto: \"" + text + "\" in \"" + whole +
                         "\" is not a number");
  }
  if (!std::isfinite(v) || v <= 0) {
    throw ObjectiveError("--pareto: rho " + text + " in \"" + whole +
                         "\" must be finite and > 0 (a log-spaced front)");
  }
  return v;
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (;;) {
    const size_t at = text.find(sep, from);
    parts.push_back(text.substr(from, at - from));
    if (at == std::string::npos) return parts;
    from = at + 1;
  }
}

}  // namespace

std::vector<double> ParseRhoList(const std::string& text) {
  std::vector<double> rhos;
  if (text.rfind("log:", 0) == 0) {
    const std::vector<std::string> p = Split(text.substr(4), ':');
    if (p.size() != 3) {
      throw ObjectiveError("--pareto: \"" + text +
                           "\": a log range is log:LO:HI:N");
    }
    const double lo = ParseRho(p[0], text), hi = ParseRho(p[1], text);
    char* end = nullptr;
    const long n = std::strtol(p[2].c_str(), &end, 10);
    if (p[2].empty() || *end != '\0' || n < 2 || n > 100) {
      throw ObjectiveError("--pareto: \"" + text + "\": N = \"" + p[2] +
                           "\" must be an integer from 2 to 100");
    }
    if (!(lo < hi)) {
      throw ObjectiveError("--pareto: \"" + text + "\": LO must be < HI");
    }
    for (long i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) / static_cast<double>(n - 1);
      const double v =
          std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
      // To 12 digits, so that a decade reads as one (1e-07, not 9.99…e-08).
      rhos.push_back(std::strtod(Short(v, 12).c_str(), nullptr));
    }
    rhos.front() = lo;  // exactly as given at both ends
    rhos.back() = hi;
    return rhos;
  }
  for (const std::string& part : Split(text, ',')) {
    rhos.push_back(ParseRho(part, text));
  }
  std::sort(rhos.begin(), rhos.end());
  if (std::adjacent_find(rhos.begin(), rhos.end()) != rhos.end()) {
    throw ObjectiveError("--pareto: \"" + text + "\" gives a rho twice");
  }
  if (rhos.size() < 2) {
    throw ObjectiveError("--pareto: \"" + text +
                         "\": a front needs at least two rho (use --rho for "
                         "one)");
  }
  return rhos;
}

std::string RhoFolder(double rho) { return "rho-" + FloatToml(rho); }

std::vector<ParetoPoint> PointsOf(const std::vector<ControllerReport>& reports,
                                  double rho, size_t n_train) {
  const size_t rms_F = MetricIndex("rms_F");
  std::vector<ParetoPoint> points;
  for (const ControllerReport& r : reports) {
    ParetoPoint p;
    p.controller = r.controller;
    p.rho = rho;
    for (const TuneDimension& d : r.dims) p.gain_names.push_back(d.name);
    p.gains = r.tuned_gains;
    p.train_objective = r.train_tuned;
    std::vector<double> rms_e, force;
    for (size_t i = 0; i < n_train && i < r.held_out.size(); ++i) {
      const Comparison& c = r.held_out[i];
      rms_e.insert(rms_e.end(), c.tuned.begin(), c.tuned.end());
      for (const RunOutcome& o : c.tuned_runs) {
        ++p.runs;
        if (o.diverged) {
          ++p.diverged;
        } else {
          force.push_back(o.metrics.at(rms_F));
        }
      }
    }
    p.rms_e = Mean(rms_e);
    std::tie(p.rms_e_lo, p.rms_e_hi) =
        BootstrapMeanInterval(rms_e, kBootstrapResamples, kBootstrapSeed,
                              r.controller + ":pareto:" + FloatToml(rho));
    p.rms_F = force.empty() ? std::nan("") : Mean(force);
    points.push_back(std::move(p));
  }
  return points;
}

void MarkDominated(std::vector<ParetoPoint>& points) {
  for (ParetoPoint& p : points) {
    p.dominated = false;
    for (const ParetoPoint& q : points) {
      if (&p == &q || q.controller != p.controller) continue;
      if (!std::isfinite(q.rms_F)) continue;
      const bool no_worse =
          q.rms_e <= p.rms_e && (!std::isfinite(p.rms_F) || q.rms_F <= p.rms_F);
      const bool better =
          q.rms_e < p.rms_e || !std::isfinite(p.rms_F) || q.rms_F < p.rms_F;
      if (no_worse && better) p.dominated = true;
    }
  }
}

std::string ParetoJson(const std::vector<ParetoPoint>& points,
                       const TuningPlan& plan) {
  JsonWriter w;
  w.BeginObject();
  w.Key("command").Value(plan.command);
  w.Key("objective").Value("ise/T + rho * effort/T");
  w.Key("held_out_on").BeginArray();
  for (const Scenario& s : plan.train) w.Value(s.name);
  w.EndArray();
  w.Key("held_out_replicates").Value(static_cast<long>(plan.held_out));
  w.Key("points").BeginArray();
  for (const ParetoPoint& p : points) {
    w.BeginObject();
    w.Key("controller").Value(p.controller);
    w.Key("rho").Value(p.rho);
    w.Key("folder").Value(RhoFolder(p.rho));
    w.Key("gains").BeginObject();
    for (size_t i = 0; i < p.gains.size(); ++i)
      w.Key(p.gain_names[i]).Value(p.gains[i]);
    w.EndObject();
    w.Key("train_objective").Value(p.train_objective);
    w.Key("rms_e").Value(p.rms_e);
    w.Key("rms_e_ci95").BeginArray().Value(p.rms_e_lo).Value(p.rms_e_hi);
    w.EndArray();
    w.Key("rms_F").Value(p.rms_F);
    w.Key("diverged").Value(p.diverged);
    w.Key("runs").Value(p.runs);
    w.Key("dominated").Value(p.dominated);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string ParetoCsv(const std::vector<ParetoPoint>& points) {
  std::string t =
      "controller,rho,rms_e,rms_e_lo,rms_e_hi,rms_F,diverged,runs,dominated,"
      "train_objective\n";
  for (const ParetoPoint& p : points) {
    t += p.controller + "," + FloatToml(p.rho) + "," + Short(p.rms_e, 17) +
         "," + Short(p.rms_e_lo, 17) + "," + Short(p.rms_e_hi, 17) + "," +
         Short(p.rms_F, 17) + "," + std::to_string(p.diverged) + "," +
         std::to_string(p.runs) + "," + (p.dominated ? "1" : "0") + "," +
         Short(p.train_objective, 17) + "\n";
  }
  return t;
}

std::string ParetoMarkdown(const std::vector<ParetoPoint>& points,
                           const TuningPlan& plan) {
  std::string on;
  for (const Scenario& s : plan.train) on += (on.empty() ? "" : ", ") + s.name;
  std::string md =
      "# Pareto fronts (method §10.2)\n\n`" + plan.command +
      "`: every controller tuned once per rho under ise/T + rho * effort/T "
      "with the same budget; each tuning held out on " +
      std::to_string(plan.held_out) + " replicates of " + on +
      ": mean rms_e (95 % bootstrap interval; a diverged run counts as 1 m) "
      "and the finished runs' mean rms_F. A dominated point is one another "
      "rho's tuning of the same controller beats in both.\n\n"
      "| controller | rho (m²/N²) | gains | rms_e | rms_F (N) | diverged | "
      "on the front |\n|---|---:|---|---:|---:|---:|---|\n";
  for (const ParetoPoint& p : points) {
    std::string g;
    for (size_t i = 0; i < p.gains.size(); ++i)
      g += (i ? ", " : "") + p.gain_names[i] + " " + Short(p.gains[i], 3);
    md += "| " + p.controller + " | " + FloatToml(p.rho) + " | " + g + " | " +
          Sci3(p.rms_e) + " [" + Sci3(p.rms_e_lo) + ", " + Sci3(p.rms_e_hi) +
          "] | " + (std::isfinite(p.rms_F) ? Sci3(p.rms_F) : "–") + " | " +
          std::to_string(p.diverged) + "/" + std::to_string(p.runs) + " | " +
          (p.dominated ? "no" : "yes") + " |\n";
  }
  return md;
}

}  // namespace rfpt
