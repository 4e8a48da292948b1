// Issue 15's reproducers, each against the rfptbench binary as a hostile user
// would run it: exit codes scripts can trust, one-line errors, no temporary
// files after an interrupt, no summary that describes other runs.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "cli_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace tu = testing_util;

// Files under `dir` whose name marks them temporary (AtomicFile's ".tmp-",
// the renderer's ".part").
std::vector<std::string> TempFilesUnder(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos || name.ends_with(".part")) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

struct Case {
  std::string args, message;
};

void ExpectBadInput(const Case& c) {
  const tu::CliResult r = tu::RunCli(c.args);
  EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
  EXPECT_THAT(r.err, Not(HasSubstr("internal error"))) << c.args;
  EXPECT_TRUE(tu::OneLine(r.err)) << c.args << ": " << r.err;
}

TEST(Reliability, RunLengthsOutsideOneCycleToTheCapExitTwo) {
  const auto dir = tu::ScratchDir("rel_length");
  const std::string out = " --out " + (dir / "out").string();
  for (const Case& c : std::vector<Case>{
           // Bug 2: 1e308 s used to overflow the cycle count and succeed.
           {"run -c pd -s nominal --set duration=1e308" + out,
            "too many cycles"},
           // Bug 4: no upper bound on work; the message gives the trace size.
           {"run -c pd -s nominal --set duration=1e12" + out, "--max-cycles"},
           {"compare -c pd -s nominal --set duration=2 --max-cycles 1000" + out,
            "more than the limit of 1000"},
           // Zero-cycle runs.
           {"run -c pd -s nominal --duration 0.00001" + out,
            "shorter than one control cycle"},
           // --duration only shortens.
           {"run -c pd -s nominal --duration 30" + out,
            "longer than scenario nominal (20 s)"},
       }) {
    ExpectBadInput(c);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const tu::CliResult big =
      tu::RunCli("run -c pd -s nominal --set duration=1e12" + out);
  EXPECT_THAT(big.err, HasSubstr(" GB)"));
}

TEST(Reliability, IntegersBeyondTwoToThe53AreNumbers) {
  const auto dir = tu::ScratchDir("rel_bigint");
  const std::string out = " --out " + (dir / "out").string();
  // Bug 1: value<double>() refused them: "internal error: bad optional
  // access". Now the nearest double, then the ordinary range checks.
  ExpectBadInput({"run -c pd -s nominal --set duration=9007199254740993" + out,
                  "--max-cycles"});
  ExpectBadInput(
      {"run -c pd -s nominal --set gains.lambda=-9223372036854775808" + out,
       "--set gains.lambda"});
  const tu::CliResult ok = tu::RunCli(
      "run -c pd -s nominal --duration 0.01 --set "
      "trace_every=1 --set gains.lambda=9007199254740993" +
      out);
  EXPECT_NE(ok.exit_code, 1) << ok.err;
  EXPECT_THAT(ok.err, Not(HasSubstr("internal error")));
}

TEST(Reliability, SetErrorsNameTheOption) {
  const auto dir = tu::ScratchDir("rel_set");
  const std::string out = " --out " + (dir / "out").string();
  for (const Case& c : std::vector<Case>{
           // Not "nominal.toml:1: duration" (the line of the --set text).
           {"run -c pd -s nominal --set duration=-1" + out,
            "--set duration: must be positive"},
           {"run -c pd -s nominal --set 'nominal.q1=[1, 2]'" + out,
            "--set nominal.q1"},
           // A newline used to drop the rest of the value silently.
           {"run -c pd -s nominal --set 'duration=3\ntrace_every=0'" + out,
            "--set duration: contains a line break"},
           {"run -c pd -s nominal --set 'trace=\"parquet\"'" + out,
            "--set trace: expected \"csv\", \"hdf5\" or \"none\""},
           {"run -c pd -s nominal --set trace=5" + out,
            "--set trace: expected \"csv\", \"hdf5\" or \"none\""},
           {"run -c pd -s nominal --trace parquet" + out, "--trace"},
       }) {
    ExpectBadInput(c);
  }
}

TEST(Reliability, DuplicateControllersAreRefused) {
  const auto dir = tu::ScratchDir("rel_dup");
  ExpectBadInput(
      {"compare -c pd,pd,pd --duration 0.01 --out " + (dir / "out").string(),
       "controller \"pd\" is listed twice"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

TEST(Reliability, NulInAModelPathIsRefused) {
  const auto dir = tu::ScratchDir("rel_nul");
  // The shipped scenario with an absolute model path that hides a NUL: it
  // used to be cut there silently.
  std::string body = tu::ReadFile(tu::DataDir() / "scenarios" / "nominal.toml");
  const size_t at = body.find("model = ");
  ASSERT_NE(at, std::string::npos);
  body.replace(at, body.find('\n', at) + 1 - at,
               "model = \"" + tu::ShippedModel("coupled_vdp.xml").string() +
                   "\\u0000.txt\"\n");
  const auto file = tu::WriteFile(dir / "nul.toml", body);
  ExpectBadInput(
      {"run -c pd -s " + file.string() + " --out " + (dir / "out").string(),
       "model: contains a NUL character"});
}

TEST(Reliability, MujocoWarningsGoIntoTheOneErrorLine) {
  const auto dir = tu::ScratchDir("rel_mjcf");
  // Bug 8: a NaN in the XML printed MuJoCo's warning, then the error.
  std::string xml = tu::ReadFile(tu::ShippedModel());
  const size_t at = xml.find("mass=\"10\"");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 9, "mass=\"nan\"");
  const auto file = tu::WriteFile(dir / "nan_mass.xml", xml);
  ExpectBadInput({"plant-check -m " + file.string(),
                  "(MuJoCo warned: XML contains a 'NaN'"});
  const auto empty = tu::WriteFile(dir / "empty.xml", "");
  ExpectBadInput(
      {"plant-check -m " + empty.string(), "not a valid MJCF model"});
}

TEST(Reliability, RenderRefusesWhatItCannotWrite) {
  const auto dir = tu::ScratchDir("rel_render");
  const std::string small = " --width 64 --height 64 --quality draft";
  for (const Case& c : std::vector<Case>{
           {"render -o " + (dir / "x.avi").string() + small,
            "give the file name the extension .mp4"},
           // Bug 6: bad_alloc or a crash before.
           {"render --speed 1e-9 -o " + (dir / "x.mp4").string() + small,
            "more than the limit of 216000"},
           {"render --speed 1e-300 -o " + (dir / "x.mp4").string() + small,
            "more than the limit"},
           {"render --duration 0.01 --speed 10 -o " + (dir / "x.mp4").string() +
                small,
            "no frame to render"},
           {"render -c pd,pd -o " + (dir / "x.mp4").string() + small,
            "listed twice"},
       }) {
    ExpectBadInput(c);
  }
  // A long but valid name: the temporary name used to exceed NAME_MAX.
  const std::string long_name = std::string(246, 'v') + ".mp4";
  const tu::CliResult r = tu::RunCli("render -c pd --duration 0.1 -o " +
                                     (dir / long_name).string() + small);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / long_name));
  EXPECT_TRUE(TempFilesUnder(dir).empty());
}

TEST(Reliability, ALockedOutputFolderIsRefused) {
  const auto dir = tu::ScratchDir("rel_lock");
  std::filesystem::create_directories(dir / "out");
  const int fd = ::open((dir / "out").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // another writer holds it
  ExpectBadInput(
      {"run -c pd -s nominal --duration 0.01 --out " + (dir / "out").string(),
       "is being written by another rfptbench"});
  ExpectBadInput(
      {"compare -c pd --duration 0.01 --out " + (dir / "out").string(),
       "is being written by another rfptbench"});
  ::close(fd);
  const tu::CliResult free = tu::RunCli(
      "run -c pd -s nominal --duration 0.01 --out " + (dir / "out").string());
  EXPECT_EQ(free.exit_code, 0) << free.err;
}

TEST(Reliability, AClosedStdoutStillGetsTheSummariesWritten) {
  const auto dir = tu::ScratchDir("rel_pipe");
  const std::string cmd =
      std::string(RFPTBENCH_BIN) + " compare -c pd,ct --duration 0.5 --out " +
      (dir / "out").string() + " 2>/dev/null | head -c 1 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.md"));
}

TEST(Reliability, AFullDiskLeavesNeitherTraceNorSummary) {
  const auto dir = tu::ScratchDir("rel_full");
  // A file-size limit of 100 kB (SIGXFSZ ignored, so writes fail with EFBIG)
  // stands in for a full disk: the trace of 1 s is about 400 kB.
  const std::string cmd =
      "trap '' XFSZ; ulimit -f 200; exec " + std::string(RFPTBENCH_BIN) +
      " run -c pd -s nominal --duration 1 --out " + (dir / "out").string() +
      " 2> " + (dir / "err").string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_THAT(tu::ReadFile(dir / "err"),
              HasSubstr("cannot write " + (dir / "out/trace.csv").string()));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trace.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
  EXPECT_TRUE(TempFilesUnder(dir).empty());
}

TEST(Reliability, AFullDiskLeavesNeitherHdf5TraceNorSummary) {
  const auto dir = tu::ScratchDir("rel_full_h5");
  // As above: the HDF5 trace of 1 s is 1000 rows × 41 doubles, 328 kB.
  const std::string cmd =
      "trap '' XFSZ; ulimit -f 200; exec " + std::string(RFPTBENCH_BIN) +
      " run -c pd -s nominal --duration 1 --trace hdf5 --out " +
      (dir / "out").string() + " 2> " + (dir / "err").string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = tu::ReadFile(dir / "err");
  EXPECT_THAT(err,
              HasSubstr("cannot write " + (dir / "out/trace.h5").string()));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trace.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
  EXPECT_TRUE(TempFilesUnder(dir).empty());
}

// Starts rfptbench `args` in the background (stdout, stderr to files).
// Waits (up to 20 s) until a temporary file shows up under `dir`.
bool AwaitTempFile(const std::filesystem::path& dir) {
  for (int i = 0; i < 400; ++i) {
    if (!TempFilesUnder(dir).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(Reliability, InterruptedCompareRemovesItsTemporaryFiles) {
  const auto dir = tu::ScratchDir("rel_sigint");
  const auto out = dir / "out";
  // An older, complete result folder first.
  ASSERT_EQ(tu::RunCli("compare -c pd,ct --duration 0.1 --out " + out.string())
                .exit_code,
            0);
  ASSERT_TRUE(std::filesystem::exists(out / "summary.json"));
  const pid_t pid = tu::Spawn(
      "compare -c pd,ct,aidcr --duration 20 --jobs 2 --out " + out.string(),
      dir / "err");
  ASSERT_TRUE(AwaitTempFile(out)) << "no trace was being written";
  kill(pid, SIGINT);
  EXPECT_EQ(tu::WaitExit(pid), 130);
  const std::string err = tu::ReadFile(dir / "err");
  EXPECT_THAT(err, AllOf(HasSubstr("interrupted by SIGINT"),
                         HasSubstr("temporary files removed"),
                         HasSubstr("no summary")));
  EXPECT_TRUE(TempFilesUnder(out).empty());
  // The old summary described runs whose folders are being replaced.
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
}

TEST(Reliability, TerminatedRenderRemovesItsPartialVideo) {
  const auto dir = tu::ScratchDir("rel_sigterm");
  const pid_t pid =
      tu::Spawn("render -c pd,aidcr --width 320 --height 240 -o " +
                    (dir / "v.mp4").string(),
                dir / "err");
  ASSERT_TRUE(AwaitTempFile(dir)) << "no video was being written";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  EXPECT_EQ(tu::WaitExit(pid), 143);
  EXPECT_THAT(tu::ReadFile(dir / "err"), HasSubstr("interrupted by SIGTERM"));
  EXPECT_TRUE(TempFilesUnder(dir).empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
}

}  // namespace
}  // namespace rfpt
