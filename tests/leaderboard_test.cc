// The leaderboard (method §10.1): its statistics on cases computed by hand,
// and `rfptbench leaderboard` refusing bad input with one line and exit 2,
// writing nothing. Every number of a real leaderboard.json is recomputed from
// the stores by tests/leaderboard/check_leaderboard.py (ctest
// leaderboard_check).
#include "sweep/leaderboard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace tu = testing_util;

constexpr double kInf = std::numeric_limits<double>::infinity();

using testing_util::Arg;

LeaderboardInput Input(std::vector<std::vector<std::vector<double>>> cells) {
  LeaderboardInput in;
  in.metric = "rms_e";
  in.controllers = {"a", "b"};
  in.replicates = static_cast<int>(cells[0][0].size());
  for (size_t c = 0; c < cells.size(); ++c) {
    LeaderboardCell cell;
    cell.cell = static_cast<long>(c);
    cell.label = "cell " + std::to_string(c);
    cell.x = cells[c];
    in.cells.push_back(cell);
  }
  return in;
}

// The first outputs of SplitMix64 from seed 0 (Vigna's splitmix64.c).
TEST(Leaderboard, SplitMix64KnownVector) {
  SplitMix64 g(0);
  EXPECT_EQ(g.Next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(g.Next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(g.Next(), 0x06C45D188009454Full);
}

// Published values: 0 of 10 → [0, 0.2775], 5 of 10 → [0.2366, 0.7634].
TEST(Leaderboard, WilsonIntervalByHand) {
  const Interval95 none = WilsonInterval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Interval95 half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  const Interval95 all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_NEAR(all.hi, 1.0, 1e-12);
}

// Two cells, two controllers, two replicates:
//   cell 0: a = [1, 3] (median 2), b = [4, 4] (4): best 2, z = 1, 2;
//   cell 1: a diverges twice (∞), b = [2, 6] (4): best 4, z = ∞, 1.
TEST(Leaderboard, ScoresProfilesIqmAndImprovementByHand) {
  const LeaderboardInput in = Input({{{1, 3}, {4, 4}}, {{kInf, kInf}, {2, 6}}});
  const LeaderboardResult r = ComputeLeaderboard(in);
  EXPECT_EQ(r.median[0], (std::vector<double>{2, 4}));
  EXPECT_EQ(r.median[1], (std::vector<double>{kInf, 4}));
  EXPECT_EQ(r.best, (std::vector<double>{2, 4}));
  EXPECT_EQ(r.score[0], (std::vector<double>{1, 2}));
  EXPECT_EQ(r.score[1], (std::vector<double>{kInf, 1}));
  EXPECT_EQ(r.tau_max, 2.0);
  const LeaderboardEntry &a = r.entries[0], &b = r.entries[1];
  EXPECT_EQ(a.share_won, 0.5);
  EXPECT_EQ(b.share_won, 0.5);
  // area: (1/|C|) Σ over finite z of (1 − log τ / log τ_max)
  EXPECT_DOUBLE_EQ(a.profile_area, 0.5);
  EXPECT_DOUBLE_EQ(b.profile_area, 0.5);
  EXPECT_EQ(a.profile_tau, (std::vector<double>{1}));
  EXPECT_EQ(a.profile_rho, (std::vector<double>{0.5}));
  EXPECT_EQ(b.profile_tau, (std::vector<double>{1, 2}));
  EXPECT_EQ(b.profile_rho, (std::vector<double>{0.5, 1}));
  // per-run scores: a = [0.5, 1.5, ∞, ∞] → IQM of [1.5, ∞] = ∞;
  // b = [2, 2, 0.5, 1.5] → IQM of [1.5, 2] = 1.75
  EXPECT_EQ(a.iqm, kInf);
  EXPECT_EQ(b.iqm, 1.75);
  // a beats b in cell 0 twice and loses cell 1 twice
  EXPECT_EQ(r.p_beats[0][1], 0.5);
  EXPECT_EQ(r.p_beats[1][0], 0.5);
  EXPECT_EQ(r.p_beats[0][0], 0.5);  // a tie with itself
  EXPECT_EQ(a.diverged, 2);
  EXPECT_EQ(a.runs, 4);
  EXPECT_EQ(a.divergence_rate, 0.5);
  EXPECT_EQ(b.diverged, 0);
  EXPECT_EQ(r.repeated_cells, 0);
}

// A cell whose replicates are one run has nothing to resample: every
// bootstrap statistic, and so both ends of each interval, is the point value.
TEST(Leaderboard, RepeatedReplicatesGiveDegenerateIntervals) {
  const LeaderboardInput in =
      Input({{{1, 1, 1}, {3, 3, 3}}, {{2, 2, 2}, {1, 1, 1}}});
  const LeaderboardResult r = ComputeLeaderboard(in);
  EXPECT_EQ(r.repeated_cells, 2);
  for (const LeaderboardEntry& e : r.entries) {
    EXPECT_EQ(e.iqm_ci.lo, e.iqm);
    EXPECT_EQ(e.iqm_ci.hi, e.iqm);
  }
  EXPECT_EQ(r.p_beats[0][1], 0.5);
  EXPECT_EQ(r.p_beats_ci[0][1].lo, 0.5);
  EXPECT_EQ(r.p_beats_ci[0][1].hi, 0.5);
}

// With one random cell the interval of P(a beats b) spans what resampling
// its replicates can give, and no more: in cell 0 a wins replicate 0 and
// loses 1 (P over the cell ∈ {0, ½, 1}), cell 1 is a tie; overall P ∈ {¼,
// ½, ¾} with the 2.5 % and 97.5 % ends at ¼ and ¾ for 2000 resamples.
TEST(Leaderboard, BootstrapResamplesReplicatesWithinCells) {
  const LeaderboardInput in = Input({{{1, 3}, {2, 2}}, {{5, 5}, {5, 5}}});
  const LeaderboardResult r = ComputeLeaderboard(in);
  EXPECT_EQ(r.p_beats[0][1], 0.5);
  EXPECT_EQ(r.p_beats_ci[0][1].lo, 0.25);
  EXPECT_EQ(r.p_beats_ci[0][1].hi, 0.75);
}

// b_c = 0: a 0 scores 1, anything else ∞; b_c = ∞ (every median diverged):
// ∞ for all, and no controller wins the cell.
TEST(Leaderboard, RatiosToZeroAndToInfinity) {
  const LeaderboardInput in =
      Input({{{0, 0}, {0.1, 0.1}}, {{kInf, kInf}, {kInf, kInf}}});
  const LeaderboardResult r = ComputeLeaderboard(in);
  EXPECT_EQ(r.score[0], (std::vector<double>{1, kInf}));
  EXPECT_EQ(r.score[1], (std::vector<double>{kInf, kInf}));
  EXPECT_EQ(r.entries[0].share_won, 0.5);
  EXPECT_EQ(r.entries[1].share_won, 0.0);
  EXPECT_EQ(r.tau_max, 1.0);
  EXPECT_EQ(r.entries[0].profile_area, 0.5);  // ρ(1) when τ_max = 1
  EXPECT_EQ(r.p_beats[0][1], 0.75);           // wins cell 0, ties cell 1
}

// ---------------------------------------------------------------- the CLI

std::string SweepText(const std::string& controllers, int replicates) {
  return "description = \"leaderboard cli\"\n"
         "scenario = [\"nominal\", \"noise\"]\n"
         "controllers = " +
         controllers + "\nreplicates = " + std::to_string(replicates) +
         "\nduration = 0.1\n";
}

std::filesystem::path MakeStore(const std::filesystem::path& dir,
                                const std::string& name,
                                const std::string& text,
                                const std::string& extra = "") {
  const auto toml = tu::WriteFile(dir / (name + ".toml"), text);
  const auto db = dir / (name + ".sqlite");
  const tu::CliResult r = tu::RunCli("sweep " + Arg(toml) + " --jobs 2 --db " +
                                     Arg(db) + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return db;
}

// One line on stderr, exit 2, and nothing in the output folder.
void ExpectRefused(const tu::CliResult& r, const std::filesystem::path& out,
                   const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(message));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "leaderboard.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "leaderboard.md"));
}

TEST(LeaderboardCli, WritesJsonAndMarkdownAndRefusesBadInput) {
  const auto dir = tu::ScratchDir("leaderboard_cli");
  const std::string two = "[\"pd\", \"rfpt-maidcr\"]";
  const auto a = MakeStore(dir, "a", SweepText(two, 2));
  const auto out = dir / "out";

  const tu::CliResult ok =
      tu::RunCli("leaderboard " + Arg(a) + " --out " + Arg(out));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, AllOf(HasSubstr("Over 2 cells (2 paired replicates"),
                            HasSubstr("What this cannot tell")));
  const std::string json = tu::ReadFile(out / "leaderboard.json");
  EXPECT_THAT(json, AllOf(HasSubstr("\"metric\": \"rms_e\""),
                          HasSubstr("\"label\": \"scenario = nominal\""),
                          HasSubstr("\"label\": \"scenario = noise\"")));
  EXPECT_THAT(tu::ReadFile(out / "leaderboard.md"),
              HasSubstr("## What this cannot tell"));
  std::filesystem::remove_all(out);

  ExpectRefused(tu::RunCli("leaderboard " + Arg(dir / "absent.sqlite") +
                           " --out " + Arg(out)),
                out, "absent.sqlite: no such sweep store");
  ExpectRefused(
      tu::RunCli("leaderboard " + Arg(a) + " --metric speed --out " + Arg(out)),
      out, "unknown metric \"speed\"");
  ExpectRefused(
      tu::RunCli("leaderboard " + Arg(a) + " " + Arg(a) + " --out " + Arg(out)),
      out, "the same sweep as");
  // Other controllers, other replicate counts, an unfinished store.
  const auto b = MakeStore(dir, "b",
                           SweepText("[\"pd\", \"ct\"]", 2) +
                               "[[axis]]\nkey = \"sensor.noise_q\"\n"
                               "values = [1e-6]\n");
  ExpectRefused(
      tu::RunCli("leaderboard " + Arg(a) + " " + Arg(b) + " --out " + Arg(out)),
      out, "every cell needs the same controllers");
  const auto c = MakeStore(dir, "c",
                           SweepText(two, 3) +
                               "[[axis]]\nkey = \"sensor.noise_q\"\n"
                               "values = [1e-6]\n");
  ExpectRefused(
      tu::RunCli("leaderboard " + Arg(a) + " " + Arg(c) + " --out " + Arg(out)),
      out, "every cell needs the same paired replicates");
  const auto half = MakeStore(dir, "half", SweepText(two, 3), "--shard 0/4");
  ExpectRefused(tu::RunCli("leaderboard " + Arg(half) + " --out " + Arg(out)),
                out, "unfinished sweep?");
  // A store without a metric's column (written before that metric existed,
  // or of another schema): ranking on that metric is refused by name, ranking
  // on another works.
  const auto old = dir / "old.sqlite";
  std::filesystem::copy_file(a, old);
  tu::DropRunsColumn(old, "itae");
  ExpectRefused(tu::RunCli("leaderboard " + Arg(old) + " --metric itae --out " +
                           Arg(out)),
                out,
                "not a store of this rfptbench's schema: its runs table has no "
                "column \"itae\"");
  const tu::CliResult old_ok =
      tu::RunCli("leaderboard " + Arg(old) + " --out " + Arg(dir / "old_out"));
  EXPECT_EQ(old_ok.exit_code, 0) << old_ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "old_out" / "leaderboard.json"));
  // Not a store at all.
  const auto text = tu::WriteFile(dir / "text.sqlite", "not a database\n");
  ExpectRefused(tu::RunCli("leaderboard " + Arg(text) + " --out " + Arg(out)),
                out, "text.sqlite");
  // An output folder that cannot be written.
  const auto file = tu::WriteFile(dir / "a_file", "x");
  const tu::CliResult bad_out =
      tu::RunCli("leaderboard " + Arg(a) + " --out " + Arg(file / "sub"));
  EXPECT_EQ(bad_out.exit_code, 2) << bad_out.err;
  EXPECT_THAT(bad_out.err, HasSubstr("cannot write to"));
  EXPECT_THAT(bad_out.out, Not(HasSubstr("Leaderboard")));
}

}  // namespace
}  // namespace rfpt
