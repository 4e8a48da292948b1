// Sweeps (method §10): a parsed sweep file (sweep/sweep_file.h) resolved —
// every cell's scenario loaded and checked — and expanded into runs in one
// canonical order, each with its id.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "io/scenario_file.h"
#include "sim/scenario.h"
#include "sweep/sweep_file.h"

namespace rfpt {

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
