// rfptbench tune as a user runs it (method §11): gain files that compare
// --gains loads, a report with the budget spent, the same gains on a re-run,
// and bad input refused with one line and exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_util.h"
#include "io/scenario_file.h"
#include "sweep/store.h"

namespace rfpt {
namespace {

using ::testing::HasSubstr;
namespace tu = testing_util;

using testing_util::Arg;

std::string Tune(const std::filesystem::path& out, const std::string& extra) {
  return "tune -c pd,rfpt -s nominal --budget 6 --replicates 1 --held-out 1 "
         "--duration 0.5 --evaluate none --jobs 2 --out " +
         Arg(out) + " " + extra;
}

TEST(TuneCli, WritesLoadableGainsAndAReportAndRepeatsItself) {
  const auto dir = tu::ScratchDir("tune_cli");
  const tu::CliResult r = tu::RunCli(Tune(dir / "a", ""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("pd           6 evaluations x 1 runs"));
  const TunedGains pd = LoadGainsFile(dir / "a" / "pd.toml");
  ASSERT_EQ(pd.count("pd"), 1u);
  const double lambda = pd.at("pd").at("lambda");
  EXPECT_GE(lambda, 1);
  EXPECT_LE(lambda, 100);
  const TunedGains rfpt = LoadGainsFile(dir / "a" / "rfpt.toml");
  EXPECT_EQ(rfpt.at("rfpt").size(), 3u);  // lambda, rfpt_Kc, rfpt_Ac
  const std::string report = tu::ReadFile(dir / "a" / "report.json");
  EXPECT_THAT(report, HasSubstr("\"budget\": 6"));
  EXPECT_THAT(report, HasSubstr("GN_CRS2_LM"));
  // Same version, same seed: the same gains.
  const tu::CliResult again = tu::RunCli(Tune(dir / "b", ""));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(tu::ReadFile(dir / "a" / "pd.toml"),
            tu::ReadFile(dir / "b" / "pd.toml"));
  // Another seed searches elsewhere.
  const tu::CliResult other = tu::RunCli(Tune(dir / "c", "--seed 5"));
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(LoadGainsFile(dir / "c" / "rfpt.toml").at("rfpt"), rfpt.at("rfpt"));
  // compare --gains runs the tuned pd: its rms_e is the report's tuned one.
  const tu::CliResult cmp =
      tu::RunCli("compare -c pd -s nominal --duration 0.5 --jobs 1 --gains " +
                 Arg(dir / "a") + " --out " + Arg(dir / "cmp"));
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  const std::string tuned_line = r.out.substr(r.out.find("pd "));
  const std::string tuned = tuned_line.substr(tuned_line.find("-> ") + 3, 9);
  EXPECT_THAT(cmp.out, HasSubstr(tuned)) << r.out << cmp.out;
}

// Killed with SIGKILL mid-search three times, then run to the end: the same
// gains and report as an uninterrupted tuning, every run stored once.
TEST(TuneCli, KilledThenResumedGivesTheUninterruptedGains) {
  const auto dir = tu::ScratchDir("tune_cli_kill");
  const std::string opts =
      "-c rfpt,slotine-li -s disturbed --budget 10 --replicates 2 --held-out 1 "
      "--duration 1 --evaluate none --jobs 2 --out ";
  ASSERT_EQ(tu::RunCli("tune " + opts + Arg(dir / "whole")).exit_code, 0);
  std::vector<std::string> args = {"tune"};
  std::istringstream words(opts + (dir / "killed").string());
  for (std::string w; words >> w;) args.push_back(w);
  for (const int ms : {300, 500, 700}) {
    tu::RunAndKill(args, std::chrono::milliseconds(ms));
  }
  // On a loaded machine all three kills can come before the first run is
  // stored: kill later until one is, so that the last run has some to resume.
  // A kill can also come between the store's creation and its header (an
  // empty store, which the next tune fills in): that counts as none stored.
  auto stored = [&]() -> size_t {
    const auto db = dir / "killed" / "tune.sqlite";
    if (!std::filesystem::exists(db)) return 0;
    try {
      return SweepStore(db).Runs().size();
    } catch (const StoreError&) {
      return 0;
    }
  };
  for (int ms = 1000; ms <= 16000 && stored() == 0; ms *= 2) {
    tu::RunAndKill(args, std::chrono::milliseconds(ms));
  }
  const tu::CliResult r = tu::RunCli("tune " + opts + Arg(dir / "killed"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("tune: resuming:"));
  for (const char* f : {"rfpt.toml", "slotine-li.toml"}) {
    EXPECT_EQ(tu::ReadFile(dir / "killed" / f), tu::ReadFile(dir / "whole" / f))
        << f;
  }
  // Every run stored once; run again, every one is read back, none rerun.
  const size_t runs = SweepStore(dir / "whole" / "tune.sqlite").Runs().size();
  EXPECT_EQ(SweepStore(dir / "killed" / "tune.sqlite").Runs().size(), runs);
  const tu::CliResult again = tu::RunCli("tune " + opts + Arg(dir / "killed"));
  EXPECT_THAT(again.out,
              HasSubstr("(" + std::to_string(runs) + " runs read back"));
  // Other options into the same folder are refused.
  const tu::CliResult other =
      tu::RunCli("tune -c rfpt -s disturbed --budget 3 --duration 1 --out " +
                 Arg(dir / "killed"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("holds the runs of another tuning"));
}

// On a generic model (method §13) "shipped" holds out that model's shipped
// scenarios (scenarios/<model>/), not every generic model's.
TEST(TuneCli, ShippedEvaluationOfAGenericModelKeepsToThatModel) {
  const auto dir = tu::ScratchDir("tune_cli_generic");
  const tu::CliResult r = tu::RunCli(
      "tune -c ct -s spatial_arm3/nominal --budget 2 --replicates 1 "
      "--held-out 1 --duration 0.05 --jobs 2 --out " +
      Arg(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = tu::ReadFile(dir / "report.md");
  size_t rows = 0;  // the held-out table's: "| ct | <scenario> | …"
  const std::string row = "\n| ct | ", gains = "\n| ct | lambda ";
  for (size_t at = report.find(row); at != std::string::npos;
       at = report.find(row, at + 1)) {
    if (report.compare(at, gains.size(), gains) != 0) ++rows;
  }
  EXPECT_EQ(rows, 2u) << report;  // spatial_arm3's nominal and disturbed
  EXPECT_THAT(report, HasSubstr("\n| ct | spatial_arm3/disturbed |"));
}

TEST(TuneCli, BadInputIsRefused) {
  const auto dir = tu::ScratchDir("tune_cli_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"tune --budget 0 --out " + Arg(dir), "--budget"},
      {"tune -c nosuch --out " + Arg(dir), "nosuch"},
      {"tune -s nominal,arm-nominal --budget 2 --duration 0.1 --out " +
           Arg(dir),
       "tune one plant at a time"},
      {"tune -s nosuch --out " + Arg(dir), "nosuch"},
      {"tune -s disturbed,disturbed --budget 2 --out " + Arg(dir),
       "-s: scenario \"disturbed\" is given twice"},
  };
  for (const auto& [args, message] : cases) {
    const tu::CliResult r = tu::RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
  }
  const tu::CliResult g =
      tu::RunCli("compare -c pd -s nominal --duration 0.1 --gains " +
                 Arg(dir / "none.toml") + " --out " + Arg(dir / "cmp"));
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_THAT(g.err, HasSubstr("no such gains file"));
}

// N of the last line's "(N runs read back", or -1.
long RunsReadBack(const std::string& out) {
  const size_t at = out.rfind("(");
  return at == std::string::npos ? -1 : std::stol(out.substr(at + 1));
}

// Issue 23: a scenario given by path is that file, always. A copy named as a
// shipped scenario used to be hashed as the shipped file (its stale runs read
// back after an edit), and one under another name could not be tuned at all.
TEST(TuneCli, AScenarioGivenByPathIsThatFile) {
  const auto dir = tu::ScratchDir("tune_cli_path");
  const std::string shipped =
      tu::ReadFile(tu::DataDir() / "scenarios/nominal.toml");
  // The copy's relative model path must still find the model.
  const std::string model = (tu::DataDir() / "models").string() + "/";
  std::string text = shipped;
  for (size_t at = text.find("../models/"); at != std::string::npos;
       at = text.find("../models/", at + model.size()))
    text.replace(at, 10, model);
  ASSERT_NE(text, shipped) << "nominal.toml names its model differently";
  const auto copy = tu::WriteFile(dir / "other" / "nominal.toml", text);
  const auto renamed = tu::WriteFile(dir / "x.toml", text);
  const std::string args = "tune -c pd -s " + Arg(copy) +
                           " --budget 3 --replicates 1 --held-out 1 "
                           "--duration 0.2 --evaluate none --jobs 2 --out " +
                           Arg(dir / "out");
  const tu::CliResult first = tu::RunCli(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  // Within one tuning the held-out runs of default and tuned gains are one
  // run when the search's best is its start: read back once.
  const long within = RunsReadBack(first.out);
  EXPECT_GE(within, 0);
  EXPECT_LE(within, 1);
  // The same command again: every run read back.
  const tu::CliResult again = tu::RunCli(args);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(RunsReadBack(again.out), 5) << again.out;  // 3 + 1 + 1
  // The copy edited (another trajectory): nothing stale is read back.
  tu::WriteFile(copy, tu::ReplaceOnce(text, "{ sin = 1.0, omega = 1.0 }",
                                      "{ sin = 0.9, omega = 1.0 }"));
  const tu::CliResult edited = tu::RunCli(args);
  ASSERT_EQ(edited.exit_code, 0) << edited.err;
  EXPECT_EQ(RunsReadBack(edited.out), within) << edited.out;
  // A path under a name no shipped scenario has.
  const tu::CliResult x = tu::RunCli(
      "tune -c pd -s " + Arg(renamed) +
      " --budget 2 --replicates 1 --held-out 1 --duration 0.2 --evaluate none "
      "--out " +
      Arg(dir / "x"));
  EXPECT_EQ(x.exit_code, 0) << x.err;
}

// The number after `"key": ` in `json`, at or after the first `from`.
double NumberAfter(const std::string& json, const std::string& key,
                   const std::string& from = "") {
  const size_t start = from.empty() ? 0 : json.find(from);
  const size_t at = json.find("\"" + key + "\": ", start);
  if (start == std::string::npos || at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " after " << from;
    return std::nan("");
  }
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

// Method §10.2's lqr objective, computed from `rfptbench run`'s summaries
// (the oracle shares no code with tune's objective): ise/T + ρ·effort/T per
// run, averaged over every run of every training scenario.
TEST(TuneCli, LqrObjectiveIsIsePlusRhoEffortPerSecondOverEveryScenario) {
  const auto dir = tu::ScratchDir("tune_cli_lqr");
  const double rho = 1e-5, duration = 0.5;
  const tu::CliResult r = tu::RunCli(
      "tune -c pd -s nominal,disturbed --budget 1 --replicates 2 "
      "--held-out 1 --duration 0.5 --evaluate none --jobs 2 --objective lqr "
      "--rho 1e-5 --out " +
      Arg(dir / "t"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = tu::ReadFile(dir / "t" / "report.json");
  EXPECT_THAT(report, HasSubstr("\"name\": \"lqr\""));
  EXPECT_THAT(report, HasSubstr("ise/T + rho * effort/T with rho = 1e-05"));
  EXPECT_THAT(tu::ReadFile(dir / "t" / "report.md"),
              HasSubstr("Objective: ise/T + rho * effort/T"));
  EXPECT_THAT(tu::ReadFile(dir / "t" / "pd.toml"),
              HasSubstr("# Objective, mean of ise/T + rho * effort/T (rho = "
                        "1e-05 m²/N²) over the training runs: default "));
  double sum = 0;
  int n = 0;
  for (const char* scenario : {"nominal", "disturbed"}) {
    for (int replicate = 0; replicate < 2; ++replicate) {
      const auto out =
          dir / (std::string(scenario) + std::to_string(replicate));
      const tu::CliResult run =
          tu::RunCli(std::string("run -c pd -s ") + scenario +
                     " --duration 0.5 --replicate " +
                     std::to_string(replicate) + " --out " + Arg(out));
      ASSERT_EQ(run.exit_code, 0) << run.err;
      const std::string summary = tu::ReadFile(out / "summary.json");
      sum += NumberAfter(summary, "ise") / duration +
             rho * NumberAfter(summary, "effort") / duration;
      ++n;
    }
  }
  // Budget 1: the one evaluation is the defaults (pd's lambda is inside its
  // interval), so default and tuned objectives are both the defaults'.
  const double expected = sum / n;
  EXPECT_NEAR(NumberAfter(report, "default", "train_objective"), expected,
              1e-12 * expected);
  EXPECT_NEAR(NumberAfter(report, "tuned", "train_objective"), expected,
              1e-12 * expected);
}

TEST(TuneCli, RobustnessTrainsOnMethod9sSet) {
  const auto dir = tu::ScratchDir("tune_cli_set");
  const tu::CliResult r = tu::RunCli(
      "tune -c pd -s robustness --budget 1 --replicates 1 --held-out 1 "
      "--duration 0.2 --evaluate none --jobs 2 --out " +
      Arg(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("1 evaluations x 7 runs"));
  const std::string report = tu::ReadFile(dir / "report.json");
  for (const char* name : {"noise", "delay", "impulse", "coloured",
                           "saturation", "mismatch", "realistic"}) {
    EXPECT_THAT(report,
                HasSubstr(std::string("\"scenario\": \"") + name + "\""));
  }
}

// --pareto: one tuning per ρ, each in its folder, and a front whose held-out
// rms_e is what `compare --gains` gives for that folder's gains.
TEST(TuneCli, ParetoTunesOncePerRhoAndItsFrontIsWhatCompareGives) {
  const auto dir = tu::ScratchDir("tune_cli_pareto");
  const tu::CliResult r = tu::RunCli(
      "tune -c pd -s disturbed --budget 6 --replicates 1 --held-out 2 "
      "--duration 0.5 --evaluate none --jobs 2 --pareto 1e-3,1e-9 --out " +
      Arg(dir / "p"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = tu::ReadFile(dir / "p" / "pareto.json");
  for (const char* rho : {"1e-09", "0.001"}) {
    const auto folder = dir / "p" / (std::string("rho-") + rho);
    ASSERT_TRUE(std::filesystem::exists(folder / "pd.toml")) << folder;
    EXPECT_THAT(tu::ReadFile(folder / "report.json"),
                HasSubstr("\"name\": \"lqr\""));
    const std::string point = "\"folder\": \"rho-" + std::string(rho) + "\"";
    ASSERT_THAT(json, HasSubstr(point));
    double sum = 0;
    for (int replicate = 1000; replicate < 1002; ++replicate) {
      const auto out =
          dir / ("cmp" + std::string(rho) + std::to_string(replicate));
      const tu::CliResult cmp = tu::RunCli(
          "compare -c pd -s disturbed --duration 0.5 --jobs 1 --replicate " +
          std::to_string(replicate) + " --gains " + Arg(folder) + " --out " +
          Arg(out));
      ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
      sum += NumberAfter(tu::ReadFile(out / "summary.json"), "rms_e");
    }
    EXPECT_NEAR(NumberAfter(json, "rms_e", point), sum / 2, 1e-12 * sum);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "p" / "pareto.csv"));
  EXPECT_THAT(tu::ReadFile(dir / "p" / "pareto.md"),
              HasSubstr("| pd | 1e-09 |"));
}

TEST(TuneCli, BadObjectivesAreRefused) {
  const auto dir = tu::ScratchDir("tune_cli_bad_objective");
  const std::string base =
      "tune -c pd -s nominal --budget 1 --duration 0.1 --out " + Arg(dir) + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--objective lqr", "--objective lqr needs --rho"},
      {"--rho 1e-5", "--rho is the lqr objective's weight"},
      {"--objective lqr --rho -1", "--rho must be a finite number >= 0"},
      {"--objective lqr --rho nan", "--rho must be a finite number >= 0"},
      {"--objective mse", "--objective"},
      {"--pareto 1e-5", "a front needs at least two rho"},
      {"--pareto 1e-5,1e-5", "gives a rho twice"},
      {"--pareto 1e-5,x", "\"x\" in \"1e-5,x\" is not a number"},
      {"--pareto 0,1e-5", "must be finite and > 0"},
      {"--pareto log:1e-5:1e-3:1", "must be an integer from 2 to 100"},
      {"--pareto log:1e-3:1e-5:3", "LO must be < HI"},
      {"--pareto log:1e-5:1e-3", "a log range is log:LO:HI:N"},
      {"--pareto 1e-5,1e-3 --rho 1e-5", "give --rho or --pareto, not both"},
      {"--pareto 1e-5,1e-3 --objective rms_e", "--pareto tunes under"},
  };
  for (const auto& [args, message] : cases) {
    const tu::CliResult r = tu::RunCli(base + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "tune.sqlite"));
}

}  // namespace
}  // namespace rfpt
