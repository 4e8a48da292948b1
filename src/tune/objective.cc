// A tuning's objective (method §10.2).
#include "tune/objective.h"

#include <algorithm>
#include <cmath>

#include "io/report.h"
#include "util/format.h"

namespace rfpt {
namespace {}  // namespace

Objective Objective::Named(const std::string& name, double rho) {
  Objective o;
  if (name == "rms_e") {
    o.kind = Kind::kRmsE;
  } else if (name == "lqr") {
    if (!std::isfinite(rho) || rho < 0) {
      throw ObjectiveError("--rho must be a finite number >= 0 (m²/N²), got " +
                           FloatToml(rho));
    }
    o.kind = Kind::kLqr;
    o.rho = rho;
  } else {
    throw ObjectiveError("unknown objective \"" + name +
                         "\" (known: rms_e, lqr)");
  }
  return o;
}

std::string Objective::name() const {
  return kind == Kind::kRmsE ? "rms_e" : "lqr";
}

std::string Objective::Formula() const {
  if (kind == Kind::kRmsE) return "rms_e (m)";
  return "ise/T + rho * effort/T with rho = " + FloatToml(rho) +
         " m²/N² (ise = Σ‖e‖²h in m²·s, effort = Σ‖F‖²h in N²·s, T the run's "
         "duration)";
}

std::string Objective::DivergedRule() const {
  if (kind == Kind::kRmsE) return "a diverged run counts as 1 m";
  return "a diverged run counts as 1e3 × the objective of the default gains "
         "on the same replicate";
}

double Objective::OfFinishedRun(const RunOutcome& outcome,
                                double duration) const {
  static const size_t rms_e = MetricIndex("rms_e");
  static const size_t ise = MetricIndex("ise");
  static const size_t effort = MetricIndex("effort");
  if (kind == Kind::kRmsE) return outcome.metrics.at(rms_e);
  // Method §10.2: the mean squared error plus ρ times the mean squared force.
  return outcome.metrics.at(ise) / duration +
         rho * outcome.metrics.at(effort) / duration;
}

std::vector<double> ObjectiveValues(const Objective& objective,
                                    std::span<const RunOutcome> outcomes,
                                    std::span<const RunOutcome> defaults,
                                    double duration, const std::string& what) {
  std::vector<double> values(outcomes.size());
  if (objective.kind == Objective::Kind::kRmsE) {
    for (size_t i = 0; i < outcomes.size(); ++i) {
      values[i] = outcomes[i].diverged
                      ? kDivergedObjective
                      : objective.OfFinishedRun(outcomes[i], duration);
    }
    return values;
  }
  if (defaults.size() != outcomes.size()) {
    throw std::logic_error("ObjectiveValues: one default run per run needed");
  }
  double finished_sum = 0;
  int finished = 0;
  for (const RunOutcome& d : defaults) {
    if (d.diverged) continue;
    finished_sum += objective.OfFinishedRun(d, duration);
    ++finished;
  }
  for (size_t i = 0; i < outcomes.size(); ++i) {
    if (!outcomes[i].diverged) {
      values[i] = objective.OfFinishedRun(outcomes[i], duration);
      continue;
    }
    double base = 0;
    if (!defaults[i].diverged) {
      base = objective.OfFinishedRun(defaults[i], duration);
    } else if (finished > 0) {
      base = finished_sum / finished;
    } else {
      throw ObjectiveError(what +
                           ": the default gains diverge on every training "
                           "replicate, so a diverged run's lqr penalty (1e3 × "
                           "the default's objective) is undefined");
    }
    values[i] = kDivergedFactor * base;
  }
  return values;
}

}  // namespace rfpt
