// The leaderboard across scenarios (method §10.1) from sweep stores.
#include "sweep/leaderboard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "control/registry.h"
#include "io/json.h"
#include "io/report.h"
#include "io/text.h"
#include "sim/stop.h"
#include "sweep/stats.h"
#include "util/format.h"

namespace rfpt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// x / b with the leaderboard's conventions for b = +∞ and b = 0.
double Ratio(double x, double b) {
  if (std::isinf(b)) return kInf;
  if (b == 0) return x == 0 ? 1.0 : kInf;
  return x / b;
}

// The median of values that may hold +∞ (sorted last): type 7, +∞ when a
// middle value is.
double MedianInf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  if (n % 2 == 1) return v[n / 2];
  if (std::isinf(v[n / 2])) return kInf;
  return SortedQuantile(v, 0.5);
}

// The type-7 quantile of sorted values that may end in +∞.
double QuantileInf(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<size_t>(std::floor(position));
  const double fraction = position - static_cast<double>(below);
  if (fraction == 0) return sorted[below];
  const double a = sorted[below], b = sorted[below + 1];
  if (std::isinf(b)) return kInf;
  return a + fraction * (b - a);
}

// The interquartile mean with +∞ sorted last: the mean after dropping ⌊n/4⌋
// values at each end (+∞ when one is kept). Sorts `v`.
double IqmInf(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const size_t cut = v.size() / 4;
  double sum = 0;
  for (size_t i = cut; i < v.size() - cut; ++i) sum += v[i];
  return sum / static_cast<double>(v.size() - 2 * cut);
}

Interval95 Percentiles(std::vector<double>& statistics) {
  std::sort(statistics.begin(), statistics.end());
  return {QuantileInf(statistics, 0.025), QuantileInf(statistics, 0.975)};
}

int Rank(const std::string& controller) {
  const auto all = AllControllers();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i]->name == controller) return static_cast<int>(i);
  }
  return static_cast<int>(all.size());
}

std::string ValueText(const StoreValue& v) {
  if (const double* d = std::get_if<double>(&v)) return Short(*d);
  return std::get<std::string>(v);
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// "0.123" / "inf"
std::string Fixed(double v, int digits = 3) {
  if (std::isinf(v)) return "∞";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f %%", 100 * v);
  return buf;
}

}  // namespace

Interval95 WilsonInterval(long successes, long n) {
  const double z = 1.959963984540054;  // Φ⁻¹(0.975)
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double denominator = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denominator;
  const double half =
      z / denominator * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

LeaderboardInput ReadLeaderboardInput(
    const std::vector<std::filesystem::path>& stores,
    const std::string& metric) {
  const size_t m = MetricIndex(metric);
  if (stores.empty()) throw std::invalid_argument("no stores given");

  LeaderboardInput in;
  in.metric = metric;
  std::string first_cell;   // where the controllers were first seen
  std::string first_store;  // and R
  std::map<std::string, std::string> hashes;  // hash → file
  for (size_t s = 0; s < stores.size(); ++s) {
    ThrowIfStopRequested();
    const std::string file = stores[s].string();
    const SweepStore store(stores[s]);
    const StoreHeader& h = store.header();
    if (const auto seen = hashes.find(h.hash); seen != hashes.end()) {
      throw std::invalid_argument(file + ": the same sweep as " + seen->second +
                                  " (hash " + h.hash +
                                  "): its cells would count twice");
    }
    hashes.emplace(h.hash, file);
    store.CheckColumns({&metric, 1});
    const std::vector<StoreRun> runs = store.Runs();
    if (runs.empty()) throw std::invalid_argument(file + ": holds no runs");
    in.stores.push_back({file, h.name, h.hash, static_cast<long>(runs.size())});

    // cell → controller → replicate → x
    std::map<long, std::map<std::string, std::map<long, double>>> cells;
    std::map<long, const StoreRun*> example;
    long replicates = 0;  // the store's R: its replicates are 0 … R−1
    for (const StoreRun& r : runs) {
      replicates = std::max(replicates, r.replicate + 1);
      double x = kInf;
      if (r.status == "finished") {
        x = r.metrics[m];
        if (std::isnan(x)) {
          throw std::invalid_argument(
              file + ": run " + r.run_id + " (" + r.controller + ", cell " +
              std::to_string(r.cell) + ", replicate " +
              std::to_string(r.replicate) + ") has no value of " + metric);
        }
        if (x < 0) {
          throw std::invalid_argument(
              file + ": " + metric + " = " + Short(x) + " < 0 in run " +
              r.run_id + ": the leaderboard's ratios need a metric ≥ 0");
        }
      }
      auto& reps = cells[r.cell][r.controller];
      if (!reps.emplace(r.replicate, x).second) {
        throw std::invalid_argument(
            file + ": cell " + std::to_string(r.cell) + " has replicate " +
            std::to_string(r.replicate) + " of " + r.controller + " twice");
      }
      example.emplace(r.cell, &r);
    }
    if (in.replicates == 0) {
      in.replicates = static_cast<int>(replicates);
      first_store = file;
    } else if (replicates != in.replicates) {
      throw std::invalid_argument(
          file + " has " + std::to_string(replicates) + " replicates, " +
          first_store + " has " + std::to_string(in.replicates) +
          ": every cell needs the same paired replicates");
    }
    for (const auto& [cell, by_controller] : cells) {
      std::string label;
      const StoreRun& e = *example.at(cell);
      for (size_t a = 0; a < h.axis_keys.size(); ++a)
        label += (label.empty() ? "" : ", ") + h.axis_keys[a] + " = " +
                 ValueText(e.axis_values[a]);
      if (label.empty()) label = "cell " + std::to_string(cell);
      const std::string where =
          file + ": cell " + std::to_string(cell) + " (" + label + ")";
      std::vector<std::string> controllers;
      for (const auto& [c, reps] : by_controller) controllers.push_back(c);
      std::sort(controllers.begin(), controllers.end(),
                [](const std::string& a, const std::string& b) {
                  return std::make_pair(Rank(a), a) <
                         std::make_pair(Rank(b), b);
                });
      if (in.controllers.empty()) {
        in.controllers = controllers;
        first_cell = where;
      } else if (controllers != in.controllers) {
        throw std::invalid_argument(where + " has the controllers " +
                                    Join(controllers) + ", " + first_cell +
                                    " has " + Join(in.controllers) +
                                    ": every cell needs the same controllers");
      }
      LeaderboardCell out;
      out.store = s;
      out.cell = cell;
      out.label = stores.size() > 1 ? h.name + ": " + label : label;
      for (const std::string& c : in.controllers) {
        const std::map<long, double>& reps = by_controller.at(c);
        // Distinct replicates in [0, R): R of them are all of them.
        if (static_cast<long>(reps.size()) != replicates) {
          throw std::invalid_argument(
              where + ": " + c + " has " + std::to_string(reps.size()) +
              " of the store's " + std::to_string(replicates) +
              " replicates: every cell needs the same paired replicates (an "
              "unfinished sweep? run it again to complete it)");
        }
        std::vector<double> x;
        for (const auto& [r, v] : reps) x.push_back(v);
        out.x.push_back(std::move(x));
      }
      in.cells.push_back(std::move(out));
    }
  }
  return in;
}

LeaderboardResult ComputeLeaderboard(const LeaderboardInput& in) {
  const size_t K = in.controllers.size();
  const size_t C = in.cells.size();
  const auto R = static_cast<size_t>(in.replicates);
  if (K == 0 || C == 0 || R == 0)
    throw std::invalid_argument("the leaderboard has no cells");
  LeaderboardResult out;
  out.entries.resize(K);
  for (size_t k = 0; k < K; ++k) out.entries[k].controller = in.controllers[k];

  // Normalised scores.
  for (const LeaderboardCell& cell : in.cells) {
    std::vector<double> median(K);
    bool repeated = true;
    for (size_t k = 0; k < K; ++k) {
      median[k] = MedianInf(cell.x[k]);
      for (size_t r = 1; r < R; ++r)
        repeated = repeated && cell.x[k][r] == cell.x[k][0];
    }
    out.repeated_cells += repeated ? 1 : 0;
    const double best = *std::min_element(median.begin(), median.end());
    std::vector<double> score(K);
    for (size_t k = 0; k < K; ++k) {
      score[k] = Ratio(median[k], best);
      if (std::isfinite(score[k]))
        out.tau_max = std::max(out.tau_max, score[k]);
    }
    out.median.push_back(std::move(median));
    out.score.push_back(std::move(score));
    out.best.push_back(best);
  }

  // Profiles, their area, the share of cells won.
  const double L = std::log10(out.tau_max);
  for (size_t k = 0; k < K; ++k) {
    LeaderboardEntry& e = out.entries[k];
    std::vector<double> z;
    for (size_t c = 0; c < C; ++c) {
      if (std::isfinite(out.score[c][k])) z.push_back(out.score[c][k]);
    }
    std::sort(z.begin(), z.end());
    long won = 0;
    double area = 0;
    for (size_t i = 0; i < z.size(); ++i) {
      won += z[i] <= 1 ? 1 : 0;
      area += L > 0 ? 1 - std::log10(z[i]) / L : 1;
      if (i + 1 == z.size() || z[i + 1] != z[i]) {
        e.profile_tau.push_back(z[i]);
        e.profile_rho.push_back(static_cast<double>(i + 1) /
                                static_cast<double>(C));
      }
    }
    e.share_won = static_cast<double>(won) / static_cast<double>(C);
    e.profile_area = L > 0 ? area / static_cast<double>(C) : e.share_won;
    for (size_t c = 0; c < C; ++c) {
      for (size_t r = 0; r < R; ++r)
        e.diverged += std::isinf(in.cells[c].x[k][r]) ? 1 : 0;
    }
    e.runs = static_cast<long>(C * R);
    e.divergence_rate =
        static_cast<double>(e.diverged) / static_cast<double>(e.runs);
    e.divergence_ci = WilsonInterval(e.diverged, e.runs);
  }

  // Per-run scores s[k][c·R + r].
  std::vector<std::vector<double>> s(K, std::vector<double>(C * R));
  for (size_t c = 0; c < C; ++c) {
    for (size_t k = 0; k < K; ++k) {
      for (size_t r = 0; r < R; ++r)
        s[k][c * R + r] = Ratio(in.cells[c].x[k][r], out.best[c]);
    }
  }
  // The statistics of one choice of replicates per cell (idx[c·R + i]).
  std::vector<double> scratch(C * R);
  const auto statistics = [&](const std::vector<size_t>& idx,
                              std::vector<double>& iqm,
                              std::vector<std::vector<double>>& p) {
    for (size_t k = 0; k < K; ++k) {
      for (size_t j = 0; j < C * R; ++j) scratch[j] = s[k][idx[j]];
      iqm[k] = IqmInf(scratch);
    }
    for (size_t a = 0; a < K; ++a) {
      for (size_t b = 0; b < K; ++b) {
        double wins = 0;
        for (size_t j = 0; j < C * R; ++j) {
          const size_t c = idx[j] / R, r = idx[j] % R;
          const double xa = in.cells[c].x[a][r], xb = in.cells[c].x[b][r];
          wins += xa < xb ? 1.0 : xa == xb ? 0.5 : 0.0;
        }
        p[a][b] = wins / static_cast<double>(C * R);
      }
    }
  };
  std::vector<size_t> idx(C * R);
  for (size_t j = 0; j < C * R; ++j) idx[j] = j;
  std::vector<double> iqm(K);
  out.p_beats.assign(K, std::vector<double>(K));
  statistics(idx, iqm, out.p_beats);
  for (size_t k = 0; k < K; ++k) out.entries[k].iqm = iqm[k];

  // The stratified bootstrap (leaderboard.h).
  const int B = kLeaderboardResamples;
  std::vector<std::vector<double>> iqm_b(K, std::vector<double>(B));
  std::vector<std::vector<std::vector<double>>> p_b(
      K, std::vector<std::vector<double>>(K, std::vector<double>(B)));
  SplitMix64 rng(kLeaderboardSeed);
  std::vector<std::vector<double>> p(K, std::vector<double>(K));
  for (int b = 0; b < B; ++b) {
    if ((b & 63) == 0) ThrowIfStopRequested();
    for (size_t c = 0; c < C; ++c) {
      for (size_t i = 0; i < R; ++i)
        idx[c * R + i] = c * R + static_cast<size_t>(rng.Next() % R);
    }
    statistics(idx, iqm, p);
    for (size_t k = 0; k < K; ++k) {
      iqm_b[k][static_cast<size_t>(b)] = iqm[k];
      for (size_t k2 = 0; k2 < K; ++k2)
        p_b[k][k2][static_cast<size_t>(b)] = p[k][k2];
    }
  }
  out.p_beats_ci.assign(K, std::vector<Interval95>(K));
  for (size_t k = 0; k < K; ++k) {
    out.entries[k].iqm_ci = Percentiles(iqm_b[k]);
    for (size_t k2 = 0; k2 < K; ++k2)
      out.p_beats_ci[k][k2] = Percentiles(p_b[k][k2]);
  }
  return out;
}

namespace {

// Controllers by IQM, then by the share of cells won (a tie keeps the input
// order).
std::vector<size_t> Ranking(const LeaderboardResult& r) {
  std::vector<size_t> order(r.entries.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const LeaderboardEntry &x = r.entries[a], &y = r.entries[b];
    if (x.iqm != y.iqm) return x.iqm < y.iqm;
    return x.share_won > y.share_won;
  });
  return order;
}

// The cells k wins: ρ_k(1) · |C|.
long CellsWon(const LeaderboardEntry& e, size_t cells) {
  return std::lround(e.share_won * static_cast<double>(cells));
}

// "1 cell", "3 cells".
std::string Cells(long n) {
  return std::to_string(n) + (n == 1 ? " cell" : " cells");
}

std::string WithInterval(double v, Interval95 i, int digits = 3) {
  return Fixed(v, digits) + " [" + Fixed(i.lo, digits) + ", " +
         Fixed(i.hi, digits) + "]";
}

}  // namespace

std::string LeaderboardVerdict(const LeaderboardInput& in,
                               const LeaderboardResult& r) {
  const std::vector<size_t> order = Ranking(r);
  const size_t C = in.cells.size();
  const LeaderboardEntry& top = r.entries[order[0]];
  std::string v =
      "Over " + std::to_string(C) + " cells (" + std::to_string(in.replicates) +
      " paired replicates each, metric " + in.metric + "), " + top.controller +
      " has the lowest interquartile mean of the normalised "
      "scores, " +
      WithInterval(top.iqm, top.iqm_ci) +
      " (1 = the best median of a cell), and wins " +
      std::to_string(CellsWon(top, C)) + " of " + std::to_string(C) + " cells";
  if (order.size() > 1) {
    const LeaderboardEntry& next = r.entries[order[1]];
    const double p = r.p_beats[order[0]][order[1]];
    const Interval95 pi = r.p_beats_ci[order[0]][order[1]];
    const bool overlap = next.iqm_ci.lo <= top.iqm_ci.hi;
    v += "; next is " + next.controller + ", " +
         WithInterval(next.iqm, next.iqm_ci) + ", winning " +
         Cells(CellsWon(next, C)) + ". " + top.controller + " beats " +
         next.controller + " in " + Fixed(p, 2) + " [" + Fixed(pi.lo, 2) +
         ", " + Fixed(pi.hi, 2) + "] of the paired runs" +
         (overlap ? ", and their IQM intervals overlap: the order of the two "
                    "is not settled by these runs"
                  : "; their IQM intervals do not overlap");
    // The controller that beats the first most often, when one does more
    // often than not: the IQM and P can disagree.
    size_t rival = order[1];
    for (const size_t k : order) {
      if (r.p_beats[k][order[0]] > r.p_beats[rival][order[0]]) rival = k;
    }
    if (r.p_beats[rival][order[0]] > 0.5) {
      const Interval95 ri = r.p_beats_ci[rival][order[0]];
      v += ". Yet " + r.entries[rival].controller + " beats " + top.controller +
           " in " + Fixed(r.p_beats[rival][order[0]], 2) + " [" +
           Fixed(ri.lo, 2) + ", " + Fixed(ri.hi, 2) + "] of the paired runs";
    }
  }
  // The most cells won, when that is not the IQM's first.
  size_t most = order[0];
  for (const size_t k : order) {
    if (r.entries[k].share_won > r.entries[most].share_won) most = k;
  }
  if (most != order[0]) {
    v += ". " + r.entries[most].controller + " wins the most cells (" +
         std::to_string(CellsWon(r.entries[most], C)) + " of " +
         std::to_string(C) + ")";
  }
  std::vector<std::string> diverging;
  for (const size_t k : order) {
    const LeaderboardEntry& e = r.entries[k];
    if (e.diverged > 0)
      diverging.push_back(e.controller + " " + Percent(e.divergence_rate) +
                          " [" + Percent(e.divergence_ci.lo) + ", " +
                          Percent(e.divergence_ci.hi) + "]");
  }
  v += ". ";
  if (diverging.empty()) {
    v += "No run diverged.";
  } else {
    v += "Diverged (share of runs, 95 % Wilson interval): " + Join(diverging) +
         ".";
  }
  const LeaderboardEntry& last = r.entries[order.back()];
  if (order.size() > 2) {
    v += " Last by IQM: " + last.controller + ", " + Fixed(last.iqm) + ".";
  }
  return v;
}

std::string LeaderboardJson(const LeaderboardInput& in,
                            const LeaderboardResult& r) {
  const size_t K = in.controllers.size();
  JsonWriter w;
  w.BeginObject();
  w.Key("metric").Value(in.metric);
  w.Key("infinity")
      .Value("null stands for +inf (a diverged run, or a ratio to one)");
  w.Key("replicates").Value(static_cast<long>(in.replicates));
  w.Key("controllers").BeginArray();
  for (const std::string& c : in.controllers) w.Value(c);
  w.EndArray();
  w.Key("stores").BeginArray();
  for (const LeaderboardStore& s : in.stores) {
    w.BeginObject();
    w.Key("file").Value(s.file);
    w.Key("name").Value(s.name);
    w.Key("hash").Value(s.hash);
    w.Key("runs").Value(s.runs);
    w.EndObject();
  }
  w.EndArray();
  w.Key("bootstrap").BeginObject();
  w.Key("resamples").Value(static_cast<long>(kLeaderboardResamples));
  w.Key("generator").Value("splitmix64");
  w.Key("seed").Value(static_cast<long>(kLeaderboardSeed));
  w.Key("scheme").Value(
      "per resample, per cell in this file's order, R draws of "
      "next() mod R: the replicates every controller of the cell takes");
  w.EndObject();
  w.Key("cells").BeginArray();
  for (size_t c = 0; c < in.cells.size(); ++c) {
    const LeaderboardCell& cell = in.cells[c];
    w.BeginObject();
    w.Key("store").Value(static_cast<long>(cell.store));
    w.Key("cell").Value(cell.cell);
    w.Key("label").Value(cell.label);
    w.Key("best_median").Value(r.best[c]);
    w.Key("median").NumberArray(r.median[c]);
    w.Key("score").NumberArray(r.score[c]);
    w.EndObject();
  }
  w.EndArray();
  w.Key("tau_max").Value(r.tau_max);
  w.Key("repeated_cells").Value(r.repeated_cells);
  w.Key("entries").BeginArray();
  for (const LeaderboardEntry& e : r.entries) {
    w.BeginObject();
    w.Key("controller").Value(e.controller);
    w.Key("iqm").Value(e.iqm);
    w.Key("iqm_ci95")
        .NumberArray(std::vector<double>{e.iqm_ci.lo, e.iqm_ci.hi});
    w.Key("share_won").Value(e.share_won);
    w.Key("profile_area").Value(e.profile_area);
    w.Key("profile_tau").NumberArray(e.profile_tau);
    w.Key("profile_rho").NumberArray(e.profile_rho);
    w.Key("runs").Value(e.runs);
    w.Key("diverged").Value(e.diverged);
    w.Key("divergence_rate").Value(e.divergence_rate);
    w.Key("divergence_wilson95")
        .NumberArray(
            std::vector<double>{e.divergence_ci.lo, e.divergence_ci.hi});
    w.EndObject();
  }
  w.EndArray();
  w.Key("p_beats").BeginArray();
  for (size_t a = 0; a < K; ++a) w.NumberArray(r.p_beats[a]);
  w.EndArray();
  for (const bool lo : {true, false}) {
    w.Key(lo ? "p_beats_ci95_lo" : "p_beats_ci95_hi").BeginArray();
    for (size_t a = 0; a < K; ++a) {
      std::vector<double> row;
      for (size_t b = 0; b < K; ++b)
        row.push_back(lo ? r.p_beats_ci[a][b].lo : r.p_beats_ci[a][b].hi);
      w.NumberArray(row);
    }
    w.EndArray();
  }
  w.Key("ranking").BeginArray();
  for (const size_t k : Ranking(r)) w.Value(in.controllers[k]);
  w.EndArray();
  w.Key("verdict").Value(LeaderboardVerdict(in, r));
  w.EndObject();
  return w.str();
}

std::string LeaderboardMarkdown(const LeaderboardInput& in,
                                const LeaderboardResult& r) {
  const size_t K = in.controllers.size();
  const size_t C = in.cells.size();
  std::vector<std::string> names;
  for (const LeaderboardStore& s : in.stores) names.push_back(s.name);
  std::string md = "# Leaderboard: " + in.metric + " over " + Join(names) +
                   "\n\n" + LeaderboardVerdict(in, r) + "\n\n";
  md += std::to_string(C) + " cells × " + std::to_string(K) +
        " controllers × " + std::to_string(in.replicates) +
        " paired replicates (method §10.1). Normalised score of a cell: a "
        "controller's median " +
        in.metric +
        " over the cell's best median (1 = best; ∞ = its median run "
        "diverged). IQM: the interquartile mean of the per-run scores over "
        "every (cell, replicate), with a stratified bootstrap 95 % interval "
        "(" +
        std::to_string(kLeaderboardResamples) +
        " resamples of the replicates within each cell, SplitMix64 seed " +
        std::to_string(kLeaderboardSeed) +
        "). Profile area: the performance profile's area on a log τ axis "
        "from 1 to " +
        Short(r.tau_max, 4) + ", over its length (1 = best everywhere).\n\n";
  md +=
      "| rank | controller | IQM score [95 % CI] | cells won | profile area "
      "| diverged [95 % Wilson] |\n|---:|---|---:|---:|---:|---:|\n";
  int rank = 0;
  for (const size_t k : Ranking(r)) {
    const LeaderboardEntry& e = r.entries[k];
    md += "| " + std::to_string(++rank) + " | " + MarkdownCell(e.controller) +
          " | " + WithInterval(e.iqm, e.iqm_ci) + " | " +
          std::to_string(CellsWon(e, C)) + "/" + std::to_string(C) + " | " +
          Fixed(e.profile_area) + " | " + std::to_string(e.diverged) + "/" +
          std::to_string(e.runs) + " " +
          WithInterval(e.divergence_rate, e.divergence_ci, 2) + " |\n";
  }
  md += "\n## P(row beats column) over paired runs [95 % CI]\n\n| |";
  std::string rule = "|---|";
  for (const std::string& c : in.controllers) {
    md += " " + MarkdownCell(c) + " |";
    rule += "---:|";
  }
  md += "\n" + rule + "\n";
  for (size_t a = 0; a < K; ++a) {
    md += "| " + MarkdownCell(in.controllers[a]) + " |";
    for (size_t b = 0; b < K; ++b) {
      md += a == b ? " — |"
                   : " " + Fixed(r.p_beats[a][b], 2) + " [" +
                         Fixed(r.p_beats_ci[a][b].lo, 2) + ", " +
                         Fixed(r.p_beats_ci[a][b].hi, 2) + "] |";
    }
    md += "\n";
  }
  md +=
      "\n## Normalised score per cell (median over the best median)\n\n| "
      "cell | best median |";
  rule = "|---|---:|";
  for (const std::string& c : in.controllers) {
    md += " " + MarkdownCell(c) + " |";
    rule += "---:|";
  }
  md += "\n" + rule + "\n";
  for (size_t c = 0; c < C; ++c) {
    md += "| " + MarkdownCell(in.cells[c].label) + " | " +
          (std::isinf(r.best[c]) ? std::string("∞") : Sci3(r.best[c])) + " |";
    for (size_t k = 0; k < K; ++k) {
      const double z = r.score[c][k];
      md += z == 1 ? " **1** |" : " " + Fixed(z, 2) + " |";
    }
    md += "\n";
  }
  md +=
      "\n## What this cannot tell\n\nThe scores rank the controllers at the "
      "gains the stores were run with, on these cells only, each weighted "
      "alike: another choice of scenarios or conditions weighs the methods "
      "differently, and a controller best at its default gains may not be "
      "best tuned. Each plant follows one family of reference trajectories; "
      "there is no model of actuator energy or of its limits beyond what a "
      "scenario's actuator keys impose, and " +
      in.metric + " alone says nothing of the control effort it costs. " +
      std::to_string(r.repeated_cells) + " of " + std::to_string(C) +
      " cells have no random element (every replicate is the same run), so "
      "their replicates add no information and the intervals rest on the "
      "others. A ratio to the best of the controllers present changes when a "
      "controller is added or removed; the runs are simulations in MuJoCo "
      "with a 1e-4 s step, not hardware.\n";
  return md;
}

}  // namespace rfpt
