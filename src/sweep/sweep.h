// Sweeps (method §10): a base scenario, controllers, axes of scenario keys and
// a replicate count, expanded into runs in one canonical order.
//
// A sweep file (sweeps/*.toml):
//
//   description = "…"
//   scenario = "noise"            # a shipped name or a .toml path (relative
//                                 # to the sweep file)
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
// slowest); run index = (cell · R + r) · C + c for controller c of C.
//
// Refused when parsed (ScenarioError naming the file): more than
// kMaxSweepRuns runs, kMaxSweepCells cells or kMaxSweepScenarios
// cells × replicates (the count in the message, e.g. "3.1e+20 runs"); a value
// twice in an axis; one key as two axes (also spelled differently:
// disturbance.1.t0 and disturbance.01.t0); an axis that changes no run (seed
// or duration when the sweep sets them, gains.<g> that every controller of the
// sweep ignores or sets per controller, gains.<c>.<g> of a controller not in
// the sweep). An axis that changes nothing for some of the controllers only is
// a warning (SweepSpec::warnings).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/scenario_file.h"
#include "sim/scenario.h"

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
  std::string scenario;  // as written
  std::filesystem::path scenario_file;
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
};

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

struct SweepRun {
  long index = 0;  // in the canonical order
  long cell = 0;
  std::string controller;
  int replicate = 0;
  uint64_t seed = 0;
  std::string id;                      // method §10's stable hash (hex)
  const Scenario* scenario = nullptr;  // the cell's, with this seed
};

// A sweep with every cell's scenario loaded and checked, and its runs.
class ResolvedSweep {
 public:
  // Throws ScenarioError naming the sweep file, the axis and the value whose
  // scenario does not load, or std::invalid_argument for a run too long.
  ResolvedSweep(SweepSpec spec, long max_cycles);
  ResolvedSweep(const ResolvedSweep&) = delete;
  ResolvedSweep& operator=(const ResolvedSweep&) = delete;

  const SweepSpec& spec() const { return spec_; }
  std::span<const SweepRun> runs() const { return runs_; }
  // The value index of every axis in `cell`.
  std::vector<int> CellValues(long cell) const;
  // A hash of every run id in order: two stores of the same sweep agree.
  const std::string& hash() const { return hash_; }
  // The runs of shard k of n: index ≡ k (mod n).
  std::vector<const SweepRun*> Shard(int k, int n) const;
  // A JSON object describing the resolved sweep (for the store and reports).
  std::string Json() const;

 private:
  SweepSpec spec_;
  std::vector<Scenario> scenarios_;  // (cell, replicate), cell-major
  std::vector<SweepRun> runs_;
  std::string hash_;
};

// "K/N" with 0 ≤ K < N; throws std::invalid_argument.
std::pair<int, int> ParseShard(const std::string& text);

}  // namespace rfpt
