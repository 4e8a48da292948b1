// Pareto fronts of cost-aware tuning (method §10.2): each controller tuned
// once per ρ of a log-spaced list under the lqr objective, every tuning
// reported by its held-out (rms_e, rms_F) on the training scenarios.
#pragma once

#include <string>
#include <vector>

#include "tune/tuning.h"

namespace rfpt {

// --pareto's list: "R1,R2,…" or "log:LO:HI:N" (N values log-spaced from LO to
// HI, both included). Every ρ finite and > 0, strictly increasing once
// sorted, no repeats; ObjectiveError naming the problem otherwise.
std::vector<double> ParseRhoList(const std::string& text);

// The folder of one ρ's gain files and reports: "rho-1e-06".
std::string RhoFolder(double rho);

struct ParetoPoint {
  std::string controller;
  double rho = 0;
  std::vector<std::string> gain_names;
  std::vector<double> gains;
  double train_objective = 0;  // the tuned gains' lqr objective, training
  // Held out, over the training scenarios' held-out replicates:
  double rms_e = 0;                   // mean, a diverged run as 1 m
  double rms_e_lo = 0, rms_e_hi = 0;  // its 95 % bootstrap interval
  double rms_F = 0;                   // mean over the finished runs (N)
  long diverged = 0, runs = 0;
  bool dominated = false;  // another ρ's tuning of the controller is no worse
                           // in both and better in one
};

// The points of one ρ's tuning (`reports`, tuned under `plan` with that ρ):
// one per controller, held out on the first `n_train` scenarios of
// plan.evaluate (the training ones).
std::vector<ParetoPoint> PointsOf(const std::vector<ControllerReport>& reports,
                                  double rho, size_t n_train);

// Marks the dominated points of each controller.
void MarkDominated(std::vector<ParetoPoint>& points);

std::string ParetoJson(const std::vector<ParetoPoint>& points,
                       const TuningPlan& plan);
std::string ParetoCsv(const std::vector<ParetoPoint>& points);
std::string ParetoMarkdown(const std::vector<ParetoPoint>& points,
                           const TuningPlan& plan);

}  // namespace rfpt
