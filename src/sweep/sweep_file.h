// Sweep files (method §10): the parsed form of a sweep — a base scenario,
// controllers, axes of scenario keys and a replicate count — and its parser.
//
// A sweep file (sweeps/*.toml):
//
//   description = "…"
//   scenario = "noise"            # a shipped name or a .toml path (relative
//                                 # to the sweep file); or a list of them,
//                                 # ["nominal", "noise", …], or a named set
//                                 # ("robustness", also inside a list): the
//                                 # scenarios are then the first axis
//   controllers = "all"           # or ["pd", "rfpt-maidcr", …]
//   replicates = 10               # R; replicate r runs with seed = seed + r
//   seed = 0                      # optional; default the scenario's seed
//   duration = 5.0                # optional: only the first T seconds
//   [[axis]]
//   key = "sensor.noise_q"        # a --set path
//   values = [1e-6, 1e-5]         # or range = { from, to, count,
//                                 #   spacing = "lin" | "log" }
//
// Cells are the Cartesian product of the axes (the first axis varies
// slowest); run index = (cell · R + r) · C + c for controller c of C. A list
// of scenarios is the axis "scenario" before the [[axis]] tables; a single
// name (not a set) is no axis, so a sweep file written before scenario lists
// has the cells, run ids and store it had.
//
// Refused when parsed (ScenarioError naming the file): more than
// kMaxSweepRuns runs, kMaxSweepCells cells or kMaxSweepScenarios
// cells × replicates (the count in the message, e.g. "3.1e+20 runs"); a value
// twice in an axis (a scenario twice in the list, also through a set); an
// [[axis]] of key "scenario"; one key as two axes (also spelled differently:
// disturbance.1.t0 and disturbance.01.t0); an axis that changes no run (seed
// or duration when the sweep sets them, gains.<g> that every controller of the
// sweep ignores or sets per controller, gains.<c>.<g> of a controller not in
// the sweep). An axis that changes nothing for some of the controllers only is
// a warning (SweepSpec::warnings).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/overrides.h"
#include "io/scenario_error.h"

namespace rfpt {

// A sweep's size limits. Every cell is loaded before the first run (0.5–0.9
// ms each on 2 cores) and every (cell, replicate) kept with its runs (about
// 3 kB): the caps bound that to about 20 s and 300 MB, in every shard (each
// resolves the whole sweep). Beyond them, split the sweep into files.
inline constexpr long kMaxSweepRuns = 10'000'000;
inline constexpr long kMaxSweepCells = 20'000;
inline constexpr long kMaxSweepScenarios = 100'000;

// One value of an axis: the TOML text given to the scenario as an override,
// and the number it is when it is one (for the store and the figures).
struct SweepValue {
  std::string toml;
  std::optional<double> number;
};

struct SweepAxis {
  std::string key;  // a scenario key path, as for --set
  std::vector<SweepValue> values;
  bool log_spacing = false;  // a log range (for the figures' x axis)
  int line = 0;              // in the sweep file, for messages
};

struct SweepSpec {
  std::string name;  // the file's stem
  std::filesystem::path file;
  std::string text;  // the file as read (kept in the store)
  std::string description;
  // `plugins = [...]`: plug-in libraries, relative to the sweep file, loaded
  // as the file is read (method §12).
  std::vector<std::filesystem::path> plugins;
  std::string scenario;  // as written (a list: its names joined by ", ")
  std::filesystem::path scenario_file;  // the first scenario's
  // Every scenario of the sweep, in order (one unless scenario_axis), and
  // their files.
  std::vector<std::string> scenarios;
  std::vector<std::filesystem::path> scenario_files;
  // `scenario` is a list or a set: axes[0] is the axis "scenario" whose values
  // are `scenarios` (strings), and a cell's scenario file is
  // scenario_files[its value index on axes[0]].
  bool scenario_axis = false;
  std::vector<std::string> controllers;
  int replicates = 1;
  std::optional<uint64_t> seed;  // absent: the scenario's
  double duration = 0;           // 0: the scenario's
  std::vector<SweepAxis> axes;
  // `gains = "path"`: tuned gains (a file or folder of `rfptbench tune`),
  // relative to the sweep file; applied to every cell as --set
  // gains.<controller>.<gain> overrides, so they are part of each run's id.
  std::string gains;
  std::vector<ScenarioOverride> gain_overrides;
  // One line each ("file:line: axis[0].key: …"), for stderr.
  std::vector<std::string> warnings;

  // Saturate at LONG_MAX instead of overflowing (a parsed spec is within
  // kMaxSweepRuns).
  long cells() const;
  long runs() const;
  // The scenario file of a cell, given its value indices on every axis.
  const std::filesystem::path& ScenarioFileOf(
      const std::vector<int>& values) const;
};

// The key of the scenario axis in the store and reports.
inline constexpr const char* kScenarioAxisKey = "scenario";

// The shipped sweeps' names (sorted), from DataDir()/sweeps/*.toml.
std::vector<std::string> ShippedSweepNames();

// `name_or_path` is a path when it ends in ".toml" or contains a '/', else the
// name of a file in DataDir()/sweeps. Throws ScenarioError naming the known
// ones.
std::filesystem::path ResolveSweepFile(const std::string& name_or_path);

// Parses a sweep file strictly; throws ScenarioError naming the file, the line
// and the key.
SweepSpec LoadSweepFile(const std::filesystem::path& file);
SweepSpec ParseSweepText(std::string_view text,
                         const std::filesystem::path& file);

}  // namespace rfpt
