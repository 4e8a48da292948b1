// The leaderboard across scenarios (method §10.1): the cells of one or more
// sweep stores (each cell a scenario × condition with the same controllers
// and R paired replicates), one metric x (lower is better; a diverged run is
// +∞), and per controller k:
//   z_{c,k} = median_r x_{c,k,r} / b_c, b_c = min_k' median_r x_{c,k'}
//     (the normalised score of cell c; 1 = best);
//   the performance profile ρ_k(τ) = |{c : z_{c,k} ≤ τ}| / |C|, its value at
//     τ = 1 (the share of cells won) and its area on a log τ axis;
//   the IQM of the per-run scores x_{c,k,r} / b_c over every (cell,
//     replicate) with a stratified bootstrap 95 % interval;
//   P(k beats k') = mean over (cell, replicate) of [x_k < x_k'] + ½ [x_k =
//     x_k'], paired by replicate, with its stratified bootstrap interval;
//   the divergence rate with its 95 % Wilson score interval.
// Ratios: b_c = +∞ (every median diverged) gives +∞ to all; b_c = 0 gives 1
// to a 0 and +∞ to anything else.
//
// The bootstrap is reproducible outside this code (docs/method.md §10.1):
// kLeaderboardResamples resamples from one SplitMix64 stream of seed
// kLeaderboardSeed; resample b draws, for each cell in the leaderboard's
// order (stores as given, cells by index) and i = 0 … R−1, the replicate
// next() mod R; every controller of the cell takes the same replicates
// (paired). The normalisers b_c stay those of the full data. An interval is
// the 2.5 % and 97.5 % type-7 quantiles of the resampled statistics (+∞
// where an end interpolates towards +∞).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sweep/store.h"

namespace rfpt {

inline constexpr int kLeaderboardResamples = 2000;
inline constexpr uint64_t kLeaderboardSeed = 0;

// SplitMix64 (Steele, Lea and Flood 2014; Vigna's reference code): state +=
// 0x9E3779B97F4A7C15, then the output mix of the new state.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  uint64_t state_;
};

struct LeaderboardStore {
  std::string file;  // as given
  std::string name;  // the sweep's
  std::string hash;
  long runs = 0;
};

struct LeaderboardCell {
  size_t store = 0;   // index into LeaderboardInput::stores
  long cell = 0;      // the store's cell index
  std::string label;  // "scenario = noise, sensor.noise_q = 1e-05"
  // x[k][r]: controller k's metric in replicate r, +∞ when it diverged.
  std::vector<std::vector<double>> x;
};

struct LeaderboardInput {
  std::string metric;
  std::vector<std::string> controllers;
  int replicates = 0;
  std::vector<LeaderboardStore> stores;
  std::vector<LeaderboardCell> cells;
};

struct Interval95 {
  double lo = 0, hi = 0;
};

struct LeaderboardEntry {
  std::string controller;
  double iqm = 0;
  Interval95 iqm_ci;
  double share_won = 0;     // ρ_k(1)
  double profile_area = 0;  // see MakeLeaderboard
  // The profile's steps: the distinct finite z_{c,k} ascending and ρ_k at
  // each.
  std::vector<double> profile_tau, profile_rho;
  long runs = 0, diverged = 0;
  double divergence_rate = 0;
  Interval95 divergence_ci;  // Wilson
};

struct LeaderboardResult {
  // [cell][k]
  std::vector<std::vector<double>> median, score;
  std::vector<double> best;  // b_c
  // The largest finite z over every cell and controller (≥ 1): the profile
  // area's right end.
  double tau_max = 1;
  std::vector<LeaderboardEntry> entries;  // in LeaderboardInput's order
  // [k][k']: P(k beats k') and its interval.
  std::vector<std::vector<double>> p_beats;
  std::vector<std::vector<Interval95>> p_beats_ci;
  // Cells whose replicates are all the same run (no random element).
  long repeated_cells = 0;
};

// Reads `stores` (sweep stores, read-only) for `metric`. Throws StoreError
// (a missing, damaged or other-schema store) or std::invalid_argument (an
// unknown metric, a store given twice or without runs, cells whose
// controllers or replicates differ, a finished run without the metric), each
// one line naming the store and the cell.
LeaderboardInput ReadLeaderboardInput(
    const std::vector<std::filesystem::path>& stores,
    const std::string& metric);

// Method §10.1 on `input`. The profile area is (1/L) ∫_0^L ρ_k(10^s) ds with
// L = log10 tau_max (ρ_k(1) when L = 0): 1 for a controller best everywhere.
LeaderboardResult ComputeLeaderboard(const LeaderboardInput& input);

// A one-paragraph verdict from the numbers.
std::string LeaderboardVerdict(const LeaderboardInput& input,
                               const LeaderboardResult& result);

// leaderboard.json (every number above; +∞ written as null) and
// leaderboard.md (the verdict, the tables, what this cannot tell).
std::string LeaderboardJson(const LeaderboardInput& input,
                            const LeaderboardResult& result);
std::string LeaderboardMarkdown(const LeaderboardInput& input,
                                const LeaderboardResult& result);

// The 95 % Wilson score interval of `successes` of `n` (n > 0).
Interval95 WilsonInterval(long successes, long n);

}  // namespace rfpt
