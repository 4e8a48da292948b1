// rfptbench sweep, sweep-merge and sweep-report as a user runs them: the same
// store for any --jobs, a sweep killed with SIGKILL and resumed, shards merged
// idempotently, conflicts and bad input refused with one line and exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "cli_util.h"
#include "io/report.h"
#include "sweep/store.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

// 2 cells × 2 controllers × 4 replicates of 1 s with sensor noise (seeded).
constexpr const char* kSweep = R"(
description = "test sweep"
scenario = "noise"
controllers = ["pd", "rfpt-maidcr"]
replicates = 4
seed = 11
duration = 1.0
[[axis]]
key = "sensor.noise_qd"
values = [1e-4, 1e-3]
)";

std::filesystem::path SweepFile(const std::filesystem::path& dir,
                                const std::string& duration = "1.0") {
  return tu::WriteFile(
      dir / "small.toml",
      tu::ReplaceOnce(kSweep, "duration = 1.0", "duration = " + duration));
}

using testing_util::Arg;

// Every run of both stores, with the same numbers (timing aside).
void ExpectSameRuns(const std::filesystem::path& a,
                    const std::filesystem::path& b, size_t expected) {
  const std::vector<StoreRun> ra = SweepStore(a).Runs();
  const std::vector<StoreRun> rb = SweepStore(b).Runs();
  ASSERT_EQ(ra.size(), expected) << a;
  ASSERT_EQ(rb.size(), expected) << b;
  for (size_t i = 0; i < ra.size(); ++i) {
    EXPECT_TRUE(ra[i].SameResult(rb[i])) << ra[i].run_id;
    EXPECT_EQ(ra[i].run_index, static_cast<long>(i));
  }
}

// A sweep needs nothing of the plant but its scenario: the arm's, over its
// initial model error and sensor noise, stores every run and reports them.
TEST(SweepCli, SweepsTheArm) {
  const auto dir = tu::ScratchDir("sweep_arm");
  const auto sweep = tu::WriteFile(dir / "arm.toml", R"(
description = "the arm, noise and model error"
scenario = "arm-disturbed"
controllers = ["rfpt", "slotine-li"]
replicates = 2
duration = 0.5
[[axis]]
key = "plant.initial_model_error"
values = [0.0, 0.2]
[[axis]]
key = "sensor.noise_q"
values = [0.0, 1e-4]
)");
  const tu::CliResult r = tu::RunCli("sweep " + Arg(sweep) + " --jobs 2 --db " +
                                     Arg(dir / "arm.sqlite"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<StoreRun> runs = SweepStore(dir / "arm.sqlite").Runs();
  ASSERT_EQ(runs.size(), 16u);
  for (const StoreRun& run : runs) EXPECT_EQ(run.status, "finished");
  // Model error changes the run; a replicate without any randomness does not.
  EXPECT_NE(runs[0].metrics[0], runs[8].metrics[0]);
  EXPECT_EQ(runs[0].metrics[0], runs[2].metrics[0]);
  const tu::CliResult report =
      tu::RunCli("sweep-report " + Arg(dir / "arm.sqlite") +
                 " --baseline rfpt --out " + Arg(dir / "rep"));
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "rep" / "report.md"));
}

TEST(SweepCli, SameStoreForAnyJobsAndAReportOfIt) {
  const auto dir = tu::ScratchDir("sweep_jobs");
  const auto sweep = SweepFile(dir);
  const tu::CliResult one = tu::RunCli(
      "sweep " + Arg(sweep) + " --jobs 1 --db " + Arg(dir / "j1.sqlite"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.out,
              HasSubstr("2 cells × 2 controllers × 4 replicates = 16 runs"));
  const tu::CliResult two = tu::RunCli(
      "sweep " + Arg(sweep) + " --jobs 2 --db " + Arg(dir / "j2.sqlite"));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  ExpectSameRuns(dir / "j1.sqlite", dir / "j2.sqlite", 16);
  // Replicates draw different noise; the same cell's controllers the same.
  const std::vector<StoreRun> runs = SweepStore(dir / "j1.sqlite").Runs();
  EXPECT_NE(runs[1].metrics[0], runs[3].metrics[0]);  // rfpt-maidcr r0, r1
  // A re-run has nothing left to do.
  const tu::CliResult again = tu::RunCli("sweep " + Arg(sweep) + " --db " +
                                         Arg(dir / "j1.sqlite") + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("16 already in"));
  EXPECT_THAT(again.out, HasSubstr("0 to run"));

  const tu::CliResult report =
      tu::RunCli("sweep-report " + Arg(dir / "j1.sqlite") + " --out " +
                 Arg(dir / "report") + " --metrics rms_e,tv_F");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  for (const char* f : {"report.json", "report.csv", "report.md"})
    EXPECT_TRUE(std::filesystem::exists(dir / "report" / f)) << f;
  const std::string csv = tu::ReadFile(dir / "report/report.csv");
  EXPECT_EQ(tu::CountLines(csv),
            1 + 2 * 2 * 2);  // header, cells × ctrl × metric
  EXPECT_THAT(tu::ReadFile(dir / "report/report.md"),
              HasSubstr("| sensor.noise_qd | pd | rfpt-maidcr |"));
}

TEST(SweepCli, KilledFiveTimesThenResumedIsTheUninterruptedStore) {
  const auto dir = tu::ScratchDir("sweep_kill");
  // 3 s runs: the whole sweep takes about 1.5 s on 2 cores, so each kill
  // lands while runs are under way.
  const auto sweep = SweepFile(dir, "3.0");
  ASSERT_EQ(tu::RunCli("sweep " + Arg(sweep) + " --jobs 2 --db " +
                       Arg(dir / "whole.sqlite"))
                .exit_code,
            0);
  const auto db = dir / "killed.sqlite";
  std::mt19937 rng(2026);  // fixed: the same kill points every time
  std::uniform_int_distribution<int> ms(100, 400);
  std::vector<size_t> counts;
  for (int k = 0; k < 5; ++k) {
    tu::RunAndKill(
        {"sweep", sweep.string(), "--jobs", "2", "--db", db.string()},
        std::chrono::milliseconds(ms(rng)));
    try {
      counts.push_back(SweepStore(db).RunIds().size());
    } catch (const StoreError&) {  // killed before its tables were made
      counts.push_back(0);
    }
  }
  const tu::CliResult last =
      tu::RunCli("sweep " + Arg(sweep) + " --jobs 2 --db " + Arg(db));
  ASSERT_EQ(last.exit_code, 0) << last.err;
  ExpectSameRuns(db, dir / "whole.sqlite", 16);
  // Progress survived the kills: the stored count never went down.
  for (size_t i = 1; i < counts.size(); ++i)
    EXPECT_GE(counts[i], counts[i - 1]);
  RecordProperty("stored_after_each_kill",
                 ::testing::PrintToString(counts).c_str());
}

TEST(SweepCli, ShardsMergeIdempotentlyAndConflictsAreRefused) {
  const auto dir = tu::ScratchDir("sweep_merge");
  const auto sweep = SweepFile(dir);
  ASSERT_EQ(
      tu::RunCli("sweep " + Arg(sweep) + " --db " + Arg(dir / "all.sqlite"))
          .exit_code,
      0);
  std::string shards;
  for (int k = 0; k < 3; ++k) {
    const auto db = dir / ("shard" + std::to_string(k) + ".sqlite");
    const tu::CliResult r =
        tu::RunCli("sweep " + Arg(sweep) + " --shard " + std::to_string(k) +
                   "/3 --db " + Arg(db));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(SweepStore(db).RunIds().size(), k == 0 ? 6u : 5u);
    shards += " " + Arg(db);
  }
  const auto merged = dir / "merged.sqlite";
  const tu::CliResult m = tu::RunCli("sweep-merge " + Arg(merged) + shards);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_THAT(m.out, HasSubstr("16 new"));
  ExpectSameRuns(merged, dir / "all.sqlite", 16);
  const tu::CliResult again = tu::RunCli("sweep-merge " + Arg(merged) + shards);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("0 new, 16 already in"));

  // A shard whose run has other numbers: refused, naming the run; the
  // merged store keeps what it had.
  const auto bad = dir / "bad.sqlite";
  std::filesystem::copy_file(dir / "shard1.sqlite", bad);
  StoreRun tampered;
  {
    SweepStore store(bad);
    tampered = store.Runs().front();
  }
  tampered.metrics[0] *= 2;
  const auto bad2 = dir / "bad2.sqlite";
  {
    SweepStore source(bad);
    SweepStore copy(bad2, source.header());
    copy.Insert(tampered);
  }
  const tu::CliResult conflict =
      tu::RunCli("sweep-merge " + Arg(merged) + " " + Arg(bad2));
  EXPECT_EQ(conflict.exit_code, 2);
  EXPECT_THAT(conflict.err, AllOf(HasSubstr("run " + tampered.run_id),
                                  HasSubstr("other numbers")));
  EXPECT_TRUE(tu::OneLine(conflict.err)) << conflict.err;
  ExpectSameRuns(merged, dir / "all.sqlite", 16);
  // Into a new store: nothing is left behind.
  const tu::CliResult fresh =
      tu::RunCli("sweep-merge " + Arg(dir / "new.sqlite") + " " +
                 Arg(dir / "all.sqlite") + " " + Arg(bad2));
  EXPECT_EQ(fresh.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "new.sqlite"));
}

TEST(SweepCli, BadInputIsOneLineAndExitTwo) {
  const auto dir = tu::ScratchDir("sweep_cli_bad");
  const auto sweep = SweepFile(dir);
  const auto other = tu::WriteFile(
      dir / "other.toml",
      tu::ReplaceOnce(kSweep, "replicates = 4", "replicates = 2"));
  ASSERT_EQ(
      tu::RunCli("sweep " + Arg(other) + " --db " + Arg(dir / "other.sqlite"))
          .exit_code,
      0);
  // A store written before a metric existed (here: without itae) reports
  // the others and refuses that one by name.
  const auto old = dir / "old.sqlite";
  std::filesystem::copy_file(dir / "other.sqlite", old);
  tu::DropRunsColumn(old, "itae");
  EXPECT_EQ(tu::RunCli("sweep-report " + Arg(old) +
                       " --metrics rms_e,tv_F --out " + Arg(dir / "old_report"))
                .exit_code,
            0);
  EXPECT_TRUE(std::filesystem::exists(dir / "old_report" / "report.md"));
  const auto text = tu::WriteFile(dir / "text.sqlite", "not a database\n");
  const auto broken =
      tu::WriteFile(dir / "broken.toml", "scenario = \"noise\"\n");
  struct Case {
    std::string args, message;
  } cases[] = {
      {"sweep " + Arg(dir / "absent.toml"), "no such sweep file"},
      {"sweep windy", "unknown sweep \"windy\""},
      {"sweep " + Arg(broken), "broken.toml:1: controllers: missing"},
      {"sweep " + Arg(sweep) + " --shard 3/3", "--shard 3/3: expected K/N"},
      {"sweep " + Arg(sweep) + " --resume --db " + Arg(dir / "none.sqlite"),
       "no such store to resume"},
      {"sweep " + Arg(sweep) + " --db " + Arg(dir / "other.sqlite"),
       "holds sweep \"other\" with other runs"},
      {"sweep " + Arg(sweep) + " --db " + Arg(text), "not a database"},
      {"sweep-report " + Arg(dir / "none.sqlite"), "no such sweep store"},
      {"sweep-report " + Arg(dir / "other.sqlite") + " --baseline ct",
       "baseline \"ct\" has no runs"},
      {"sweep-report " + Arg(dir / "other.sqlite") + " --metrics rms_q",
       "unknown metric \"rms_q\""},
      {"sweep-report " + Arg(old) + " --metrics rms_e,itae --out " +
           Arg(dir / "old_itae"),
       "its runs table has no column \"itae\""},
      {"sweep-merge " + Arg(dir / "m.sqlite") + " " +
           Arg(dir / "other.sqlite") + " " + Arg(text),
       "text.sqlite: file is not a database"},
  };
  for (const Case& c : cases) {
    const tu::CliResult r = tu::RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
    EXPECT_TRUE(tu::OneLine(r.err)) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "none.sqlite"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.sqlite"));
  EXPECT_FALSE(std::filesystem::exists(dir / "old_itae"));
}

// Issue 24: a sweep too large (its size once overflowed to 2 or 0 cells), with
// a cell twice or an axis that changes nothing is refused before any store is
// made; an axis idle for some controllers is a warning and the sweep runs.
TEST(SweepCli, OversizedRepeatedOrIdleAxesAreRefusedBeforeTheStore) {
  const auto dir = tu::ScratchDir("sweep_refused");
  const std::string head = "scenario = \"noise\"\ncontrollers = [\"pd\"]\n";
  std::string five = head;
  for (const long n : {28174, 12301, 10223, 6709, 13193}) {
    five += "[[axis]]\nkey = \"sensor.noise_q" + std::to_string(n) +
            "\"\nrange = { from = 0.0, to = 1.0, count = " + std::to_string(n) +
            " }\n";
  }
  struct Case {
    std::string text, message;
  } cases[] = {
      {five, "3.1e+20 runs"},
      {head + "[[axis]]\nkey = \"sensor.noise_q\"\nvalues = [1e-4, 1e-4]\n",
       "1e-04 is there twice"},
      {head + "[[axis]]\nkey = \"sensor.noise_q\"\nvalues = [1e-4]\n" +
           "[[axis]]\nkey = \"sensor.noise_q\"\nvalues = [1e-3]\n",
       "\"sensor.noise_q\" is already an axis"},
      {head + "seed = 3\n[[axis]]\nkey = \"seed\"\nvalues = [1, 2]\n",
       "\"seed\" changes no run"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const auto file =
        tu::WriteFile(dir / ("s" + std::to_string(k) + ".toml"), c.text);
    const auto db = dir / ("s" + std::to_string(k++) + ".sqlite");
    const tu::CliResult r =
        tu::RunCli("sweep " + Arg(file) + " --db " + Arg(db));
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message));
    EXPECT_TRUE(tu::OneLine(r.err)) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists(db)) << c.message;
  }
  const auto idle = tu::WriteFile(
      dir / "idle.toml",
      "scenario = \"noise\"\ncontrollers = [\"pd\", \"aidcr\"]\nduration = "
      "0.1\n[[axis]]\nkey = \"gains.aidcr_gamma\"\nvalues = [50.0, 100.0]\n");
  const tu::CliResult r =
      tu::RunCli("sweep " + Arg(idle) + " --db " + Arg(dir / "idle.sqlite"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rfptbench: warning: " + idle.string() +
                               ":4: axis[0].key: \"gains.aidcr_gamma\" changes "
                               "nothing for some controllers (pd: it has no "
                               "aidcr_gamma)"));
  EXPECT_THAT(r.out, HasSubstr("4 runs"));
}

}  // namespace
}  // namespace rfpt
