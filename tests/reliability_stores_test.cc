// Issue 24's reproducers (the second reliability pass), each against the
// rfptbench binary or the library as a hostile user would use them: signals
// in short runs, in merge and report and in commands that poll for none;
// stores that are hard-linked, read-only, damaged, locked or hand-edited;
// tuned-gain folders that cannot be read or that disagree; models that name
// a FIFO.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli_util.h"
#include "io/report.h"
#include "sim/stop.h"
#include "sweep/store.h"
#include "sweep/sweep.h"
#include "sweep/sweep_report.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace tu = testing_util;

using testing_util::Arg;

void ExpectBadInput(const tu::CliResult& r, const std::string& message,
                    const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << "\n" << r.err;
  EXPECT_THAT(r.err, HasSubstr(message)) << what;
  EXPECT_THAT(r.err, Not(HasSubstr("internal error"))) << what;
  EXPECT_TRUE(tu::OneLine(r.err)) << what << ": " << r.err;
}

// Runs as root on CI, where no permission bit stops anyone: the commands
// that must meet a permission error run as `nobody` there.
std::string AsUnprivileged() {
  return ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups"
                          : "";
}

// A small sweep: `cells` values of the noise axis × pd, ct × 2 replicates of
// `duration` seconds.
std::filesystem::path SweepFile(const std::filesystem::path& dir, int cells,
                                const std::string& duration,
                                const std::string& name = "small.toml") {
  std::string values;
  for (int i = 0; i < cells; ++i)
    values += (i == 0 ? "" : ", ") + std::to_string(1e-6 * (i + 1));
  return tu::WriteFile(dir / name,
                       "description = \"issue 24\"\n"
                       "scenario = \"noise\"\n"
                       "controllers = [\"pd\", \"ct\"]\n"
                       "replicates = 2\n"
                       "duration = " +
                           duration +
                           "\n"
                           "[[axis]]\n"
                           "key = \"sensor.noise_q\"\n"
                           "values = [" +
                           values + "]\n");
}

// Runs one SQL statement on `db` with Python's sqlite3 module (not the
// store's code): the exit status.
int SqliteExec(const std::filesystem::path& db, const std::string& sql) {
  const std::string cmd =
      "python3 -c 'import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); "
      "c.execute(sys.argv[2]); c.commit(); c.close()' " +
      Arg(db) + " \"" + sql + "\"";
  return std::system(cmd.c_str());
}

long StoredRuns(const std::filesystem::path& db) {
  return static_cast<long>(SweepStore(db).RunIds().size());
}

// Bug 1: runs of 100 cycles never reached the every-4096-cycles check: the
// sweep ran to its end and exited 0.
TEST(Signals, ASweepOfShortRunsStopsOnTheFirstSignal) {
  const auto dir = tu::ScratchDir("rel24_short_sweep");
  const auto sweep = SweepFile(dir, 2500, "0.01");  // 10 000 runs
  const auto db = dir / "s.sqlite";
  const pid_t pid = tu::Spawn(
      "sweep " + Arg(sweep) + " --jobs 2 --db " + Arg(db), dir / "err");
  // Until the first runs are stored (the store exists).
  for (int i = 0; i < 400 && !std::filesystem::exists(db); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  EXPECT_EQ(tu::WaitExit(pid), 143);
  EXPECT_THAT(tu::ReadFile(dir / "err"), HasSubstr("interrupted by SIGTERM"));
  EXPECT_LT(StoredRuns(db), 10000);
}

TEST(Signals, ATuningOfShortRunsStopsOnTheFirstSignal) {
  const auto dir = tu::ScratchDir("rel24_short_tune");
  const pid_t pid = tu::Spawn(
      "tune -c pd,ct,aidcr -s nominal --duration 0.01 --budget 2000 "
      "--replicates 2 --evaluate none --jobs 2 --out " +
          Arg(dir / "out"),
      dir / "err");
  for (int i = 0; i < 400 && !std::filesystem::exists(dir / "out/tune.sqlite");
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  EXPECT_EQ(tu::WaitExit(pid), 130);
  EXPECT_FALSE(std::filesystem::exists(dir / "out/report.json"));
}

// Bug 8, second half: a command that polls for no signal (plant-check runs
// its own loops) ended only after its whole run; the first signal ends it.
TEST(Signals, TheFirstSignalEndsACommandThatDoesNotPoll) {
  const auto dir = tu::ScratchDir("rel24_plant_check");
  const pid_t pid = tu::Spawn("plant-check --duration 200", dir / "err");
  ASSERT_TRUE(tu::WaitForHandler(pid, SIGTERM));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // in its loop
  kill(pid, SIGTERM);
  EXPECT_EQ(tu::WaitExit(pid), 143);
  EXPECT_THAT(tu::ReadFile(dir / "err"), HasSubstr("interrupted by SIGTERM"));
}

// A store of `runs` made-up runs (2 controllers × replicates, one cell).
std::filesystem::path FakeStore(const std::filesystem::path& file, long runs) {
  StoreHeader h;
  h.name = "fake";
  h.hash = "0123";
  h.spec_json = "{}";
  h.tool_version = "test";
  h.runs_expected = runs;
  SweepStore store(file, h);
  std::vector<StoreRun> all;
  for (long i = 0; i < runs; ++i) {
    StoreRun r;
    r.run_id = "run" + std::to_string(i);
    r.run_index = i;
    r.controller = i % 2 == 0 ? "pd" : "ct";
    r.replicate = i / 2;
    r.status = "finished";
    r.metrics.assign(MetricNames().size(), 1.0 + 1e-3 * static_cast<double>(i));
    all.push_back(r);
  }
  store.InsertAll(all);
  return file;
}

// Bug 2: sweep-merge and sweep-report ran to their end through a signal.
TEST(Signals, MergeAndReportStopOnASignal) {
  const auto dir = tu::ScratchDir("rel24_merge_report");
  const auto in = FakeStore(dir / "in.sqlite", 3000);
  const SweepStore store(in);
  RequestStopForTest(SIGINT);
  EXPECT_THROW(MakeSweepReport(store, SweepReportOptions{}), Interrupted);
  {
    StoreHeader h = store.header();
    SweepStore out(dir / "out.sqlite", h);
    EXPECT_THROW(out.InsertAll(store.Runs()), Interrupted);
    RequestStopForTest(0);
    EXPECT_TRUE(out.RunIds().empty()) << "the interrupted merge rolled back";
  }
  RequestStopForTest(0);
  EXPECT_NO_THROW(MakeSweepReport(store, SweepReportOptions{}));
}

// Bug 5: a hard link to the output passed the output-is-an-input check.
TEST(Stores, AHardLinkToTheOutputIsTheOutput) {
  const auto dir = tu::ScratchDir("rel24_hardlink");
  const auto in = FakeStore(dir / "s1.sqlite", 8);
  ASSERT_EQ(tu::RunCli("sweep-merge " + Arg(dir / "o.sqlite") + " " + Arg(in))
                .exit_code,
            0);
  std::filesystem::create_hard_link(dir / "o.sqlite", dir / "oh.sqlite");
  ExpectBadInput(tu::RunCli("sweep-merge " + Arg(dir / "oh.sqlite") + " " +
                            Arg(dir / "o.sqlite") + " " + Arg(in)),
                 "is the output store itself (a hard link to", "hard link");
  EXPECT_FALSE(std::filesystem::exists(dir / "o.sqlite-wal"));
}

// Bug 6: a read-only store (mode 444 in a folder of mode 555) could not be
// reported or merged from; in a writable folder the report left -wal and -shm.
TEST(Stores, AReadOnlyStoreIsReportedAndMergedAndNothingIsLeftBeside) {
  const auto dir = tu::ScratchDir("rel24_readonly");
  const auto ro = dir / "ro";
  std::filesystem::create_directories(ro);
  FakeStore(ro / "s.sqlite", 8);
  // A store left in WAL mode, as a killed writer leaves it, and one that a
  // writer closed (a rollback journal).
  FakeStore(ro / "w.sqlite", 8);
  ASSERT_EQ(SqliteExec(ro / "w.sqlite", "PRAGMA journal_mode=WAL"), 0);
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  ::chmod(out.c_str(), 0777);
  ::chmod((ro / "s.sqlite").c_str(), 0444);
  ::chmod((ro / "w.sqlite").c_str(), 0444);
  ::chmod(ro.c_str(), 0555);
  for (const char* name : {"s.sqlite", "w.sqlite"}) {
    const tu::CliResult report = tu::RunCli(
        "sweep-report " + Arg(ro / name) + " --out " + Arg(out / name),
        AsUnprivileged());
    EXPECT_EQ(report.exit_code, 0) << name << ": " << report.err;
    EXPECT_TRUE(std::filesystem::exists(out / name / "report.json")) << name;
    const tu::CliResult merge =
        tu::RunCli("sweep-merge " + Arg(out / (std::string("m-") + name)) +
                       " " + Arg(ro / name),
                   AsUnprivileged());
    EXPECT_EQ(merge.exit_code, 0) << name << ": " << merge.err;
  }
  ::chmod(ro.c_str(), 0755);
  std::vector<std::string> beside;
  for (const auto& e : std::filesystem::directory_iterator(ro))
    beside.push_back(e.path().filename().string());
  std::sort(beside.begin(), beside.end());
  EXPECT_THAT(beside, ::testing::ElementsAre("s.sqlite", "w.sqlite"));

  // In a writable folder: the report leaves only its own files.
  const auto rw = dir / "rw";
  std::filesystem::create_directories(rw);
  FakeStore(rw / "s.sqlite", 8);
  ASSERT_EQ(tu::RunCli("sweep-report " + Arg(rw / "s.sqlite")).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(rw / "s.sqlite-wal"));
  EXPECT_FALSE(std::filesystem::exists(rw / "s.sqlite-shm"));
}

// A store with garbage in its middle passed resume (only the id index was
// read) and failed the report later.
TEST(Stores, ADamagedStoreIsRefusedOnResume) {
  const auto dir = tu::ScratchDir("rel24_damaged");
  const auto sweep = SweepFile(dir, 16, "0.01");
  const auto db = dir / "d.sqlite";
  ASSERT_EQ(tu::RunCli("sweep " + Arg(sweep) + " --db " + Arg(db)).exit_code,
            0);
  const auto size = std::filesystem::file_size(db);
  ASSERT_GT(size, 4u * 4096u);
  {
    const int fd = ::open(db.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    std::string garbage(4096, '\0');
    for (size_t i = 0; i < garbage.size(); ++i)
      garbage[i] = static_cast<char>((i * 131 + 7) % 251);
    ASSERT_EQ(::pwrite(fd, garbage.data(), garbage.size(), 2 * 4096),
              static_cast<ssize_t>(garbage.size()));
    ::close(fd);
  }
  ExpectBadInput(
      tu::RunCli("sweep " + Arg(sweep) + " --resume --db " + Arg(db)),
      "is damaged (SQLite's quick_check", "damaged store");
}

// Two sweeps on one store: the second re-ran most runs. The writer holds the
// store: a second writer is refused.
TEST(Stores, ASecondWriterOfAStoreIsRefused) {
  const auto dir = tu::ScratchDir("rel24_locked");
  const auto sweep = SweepFile(dir, 2, "0.01");
  const auto db = dir / "l.sqlite";
  ASSERT_EQ(tu::RunCli("sweep " + Arg(sweep) + " --db " + Arg(db)).exit_code,
            0);
  const long stored = StoredRuns(db);
  {
    // This process's store stands for the first writer. Its header is the
    // sweep's own, read back.
    const StoreHeader h = SweepStore(db).header();
    const SweepStore first(db, h);
    ExpectBadInput(tu::RunCli("sweep " + Arg(sweep) + " --db " + Arg(db)),
                   "is being written by another rfptbench", "second sweep");
    ExpectBadInput(tu::RunCli("sweep-merge " + Arg(db) + " " +
                              Arg(FakeStore(dir / "other.sqlite", 2))),
                   "is being written by another rfptbench", "merge into it");
  }
  EXPECT_EQ(tu::RunCli("sweep " + Arg(sweep) + " --db " + Arg(db)).exit_code,
            0);
  EXPECT_EQ(StoredRuns(db), stored);
}

TEST(Stores, ReportOptionsAndHandEditedSpecsAreChecked) {
  const auto dir = tu::ScratchDir("rel24_report_options");
  const auto db = FakeStore(dir / "s.sqlite", 8);
  ExpectBadInput(tu::RunCli("sweep-report " + Arg(db) + " --metrics ''"),
                 "empty metric name", "--metrics ''");
  ExpectBadInput(
      tu::RunCli("sweep-report " + Arg(db) + " --metrics rms_e,rms_e"),
      "metric \"rms_e\" is chosen twice", "repeated metric");
  // A store named without ".sqlite": the report goes beside it, not into it.
  std::filesystem::copy_file(db, dir / "plain");
  const tu::CliResult plain = tu::RunCli("sweep-report " + Arg(dir / "plain"));
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "plain-report/report.json"));
  // A hand-edited spec that is not JSON.
  ASSERT_EQ(SqliteExec(db, "UPDATE sweep SET spec = '{oops'"), 0);
  ExpectBadInput(
      tu::RunCli("sweep-report " + Arg(db) + " --out " + Arg(dir / "r")),
      "spec is not valid JSON", "hand-edited spec");
  EXPECT_FALSE(std::filesystem::exists(dir / "r/report.json"));
}

// Bug 7 and the conflict between tuned-gain files.
TEST(TunedGains, AnUnreadableFolderAndConflictingFilesAreRefused) {
  const auto dir = tu::ScratchDir("rel24_gains");
  const auto closed = dir / "closed";
  std::filesystem::create_directories(closed);
  tu::WriteFile(closed / "pd.toml", "[gains.pd]\nlambda = 20\n");
  ::chmod(closed.c_str(), 0);
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  ::chmod(out.c_str(), 0777);
  ExpectBadInput(tu::RunCli("compare -c pd --duration 0.01 --gains " +
                                Arg(closed) + " --out " + Arg(out),
                            AsUnprivileged()),
                 closed.string() + ": cannot read the tuned-gains folder",
                 "mode 000");
  ::chmod(closed.c_str(), 0755);

  const auto two = dir / "two";
  tu::WriteFile(two / "a.toml", "[gains.pd]\nlambda = 20\n");
  tu::WriteFile(two / "b.toml", "[gains.pd]\nlambda = 30\n");
  ExpectBadInput(tu::RunCli("compare -c pd --duration 0.01 --gains " +
                            Arg(two) + " --out " + Arg(out)),
                 "gains.pd.lambda is also set by " + (two / "a.toml").string(),
                 "two files, one gain");
}

// Bug 8: an include that is a FIFO blocked the loader in open() for ever.
TEST(Models, AnIncludeThatIsNotARegularFileIsRefused) {
  const auto dir = tu::ScratchDir("rel24_fifo");
  const auto fifo = dir / "part.xml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string model =
      tu::ReadFile(tu::DataDir() / "models/coupled_vdp.xml");
  const size_t at = model.find("<worldbody>");
  ASSERT_NE(at, std::string::npos);
  const auto file = tu::WriteFile(
      dir / "m.xml", model.substr(0, at) + "<include file=\"part.xml\"/>\n" +
                         model.substr(at));
  // `timeout`: without the check the loader blocks, and the test must end.
  ExpectBadInput(
      tu::RunCli("plant-check -m " + Arg(file), "timeout -s KILL 20"),
      "file=\"part.xml\" (in " + file.string() + ") is not a regular file",
      "FIFO include");
}

// tune --evaluate naming another plant's scenario is refused (README,
// "Tuning"), not dropped without a word.
TEST(Tune, EvaluatingAnotherPlantsScenarioIsRefused) {
  const auto dir = tu::ScratchDir("rel24_tune_evaluate");
  ExpectBadInput(tu::RunCli("tune -c pd -s nominal --duration 0.01 --budget 2 "
                            "--replicates 1 --evaluate arm-nominal --out " +
                            Arg(dir / "out")),
                 "--evaluate: scenario \"arm-nominal\" is for plant "
                 "planar_arm2",
                 "another plant");
}

}  // namespace
}  // namespace rfpt
