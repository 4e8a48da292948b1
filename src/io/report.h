// Summaries of episodes: JSON (documented in the README), CSV, Markdown and
// terminal tables.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/episode.h"
#include "sim/scenario.h"

namespace rfpt {

// The metric keys of a run's summary (method §6), in output order.
std::vector<std::string> MetricNames();
// The index of metric `name` in MetricNames(); throws std::invalid_argument
// "unknown metric "name" (known: …)" for a name that is none.
size_t MetricIndex(std::string_view name);
// A run's metrics in MetricNames() order.
std::vector<double> MetricValues(const Metrics& m);

// One run as a JSON object: method §6's metric names as keys, Θ̂_end as "theta",
// the timing fields apart under "timing".
void WriteRunJson(class JsonWriter& w, const EpisodeResult& r);
std::string RunSummaryJson(const EpisodeResult& r);
// {"controllers": [registry order], "plants": [...], "scenarios": [...],
// "runs": [...]}: the runs with what a reader needs to interpret them (the
// plants' parameter names, units and true Θ, trace columns; the scenarios'
// disturbance windows), see io/metadata.h.
std::string CompareSummaryJson(const std::vector<EpisodeResult>& runs,
                               std::span<const Scenario> scenarios);
// One row per run, the same fields flattened (theta_1 … theta_12).
std::string CompareSummaryCsv(const std::vector<EpisodeResult>& runs);

// The compare table: one row per controller, a group of columns per scenario.
// `markdown` selects a Markdown table instead of aligned plain text. The
// window column is labelled by the scenario's own window (of `scenarios`, by
// name; method §6's default for one not among them).
std::string CompareTable(const std::vector<EpisodeResult>& runs, bool markdown,
                         std::span<const Scenario> scenarios = {});

// A few lines for `rfptbench run`, the metrics' windows labelled as
// `windows` has them.
std::string RunSummaryText(const EpisodeResult& r,
                           const MetricWindows& windows = {});

}  // namespace rfpt
