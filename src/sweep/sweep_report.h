// `rfptbench sweep-report`: method §10's aggregates of a sweep store per
// (cell, controller) and metric, and each controller's probability of
// improvement over a baseline, as JSON, CSV and Markdown.
//
// Per (cell, controller, metric), over the runs that finished (a diverged run
// counts only in the divergence rate, and as +inf in the probability of
// improvement): n, median, IQM, mean with its 95 % bootstrap interval,
// CVaR₀.₉, and the divergence rate over all the cell's runs of the controller.
#pragma once

#include <string>
#include <vector>

#include "sweep/store.h"

namespace rfpt {

struct SweepReportOptions {
  std::vector<std::string> metrics = {"rms_e",     "rms_e_late", "max_e",
                                      "theta_err", "effort",     "tv_F"};
  std::string baseline = "pd";
};

struct SweepReport {
  std::string json, csv, markdown;
  long runs_found = 0, runs_expected = 0;
};

// Throws std::invalid_argument for an unknown metric or a baseline that has
// no runs in the store.
SweepReport MakeSweepReport(const SweepStore& store,
                            const SweepReportOptions& options);

}  // namespace rfpt
