// A tuning's reports (method §11): the gains file of each controller (a
// [gains.<controller>] table that `compare --gains` and sweeps load), and the
// JSON and Markdown summary of every controller's search and held-out runs.
#pragma once

#include <string>
#include <vector>

#include "tune/tuning.h"

namespace rfpt {

std::string GainsToml(const ControllerReport& report, const TuningPlan& plan);
std::string TuningReportJson(const std::vector<ControllerReport>& reports,
                             const TuningPlan& plan);
std::string TuningReportMarkdown(const std::vector<ControllerReport>& reports,
                                 const TuningPlan& plan);

}  // namespace rfpt
