// Plug-in controllers (method §12): the built-in ct and rfpt-maidcr
// re-implemented through the ABI alone (tests/plugins/reference_controllers.c,
// which shares no code with src/) give the built-ins' numbers; the adapter
// keeps the cycle contract; every refusal is one line and exit 2; a rebuilt
// plug-in's runs get new ids.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "cli_util.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "experiment/run_id.h"
#include "io/report.h"
#include "plugin/plugin_library.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;
using ::testing::HasSubstr;
using ::testing::Not;

void LoadReference() {
  const std::vector<std::string> names = LoadPlugin(REF_PLUGIN);
  ASSERT_EQ(names, (std::vector<std::string>{"ref-ct", "ref-rfpt-maidcr"}));
}

// a and b equal to `rel` relative (both NaN counts as equal: a metric the
// controllers both leave undefined).
::testing::AssertionResult Close(const char* what, double a, double b,
                                 double rel) {
  if (std::isnan(a) && std::isnan(b)) return ::testing::AssertionSuccess();
  if (std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << what << ": " << a << " vs " << b << " (relative "
         << std::abs(a - b) / std::max(std::abs(a), std::abs(b)) << ")";
}

::testing::AssertionResult SameMetrics(const Metrics& a, const Metrics& b,
                                       double rel) {
  // Every metric of the summary, by io/report.h's own list.
  const std::vector<std::string> names = MetricNames();
  const std::vector<double> va = MetricValues(a), vb = MetricValues(b);
  for (size_t k = 0; k < names.size(); ++k) {
    const auto r = Close(names[k].c_str(), va[k], vb[k], rel);
    if (!r) return r;
  }
  if (a.theta.size() != b.theta.size())
    return ::testing::AssertionFailure() << "Θ̂ sizes differ";
  for (size_t k = 0; k < a.theta.size(); ++k) {
    if (!Close("theta", a.theta[k], b.theta[k], rel)) {
      return Close("theta", a.theta[k], b.theta[k], rel)
             << " (entry " << k << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

struct Pair {
  std::string builtin, plugin, scenario;
  friend void PrintTo(const Pair& p, std::ostream* os) {
    *os << p.plugin << " vs " << p.builtin << " on " << p.scenario;
  }
};

class ReferencePlugin : public ::testing::TestWithParam<Pair> {};

// The summary of the built-in and of its re-implementation to 1e-12
// relative, over the whole scenario.
TEST_P(ReferencePlugin, GivesTheBuiltInsSummary) {
  LoadReference();
  const Scenario s = tu::ShippedScenario(GetParam().scenario);
  const EpisodeResult builtin = RunOne({GetParam().builtin, &s, {}});
  const EpisodeResult plugin = RunOne({GetParam().plugin, &s, {}});
  ASSERT_FALSE(builtin.diverged_at.has_value());
  EXPECT_EQ(plugin.cycles_run, builtin.cycles_run);
  EXPECT_TRUE(SameMetrics(plugin.metrics, builtin.metrics, 1e-12));
  EXPECT_GT(builtin.metrics.rms_e, 0);
}

INSTANTIATE_TEST_SUITE_P(
    , ReferencePlugin,
    ::testing::Values(Pair{"ct", "ref-ct", "nominal"},
                      Pair{"ct", "ref-ct", "disturbed"},
                      Pair{"ct", "ref-ct", "arm-disturbed"},
                      Pair{"rfpt-maidcr", "ref-rfpt-maidcr", "nominal"},
                      Pair{"rfpt-maidcr", "ref-rfpt-maidcr", "disturbed"},
                      Pair{"rfpt-maidcr", "ref-rfpt-maidcr", "arm-disturbed"}),
    [](const ::testing::TestParamInfo<Pair>& param_info) {
      std::string n = param_info.param.plugin + "_" + param_info.param.scenario;
      for (char& c : n)
        if (c == '-') c = '_';
      return n;
    });

// The comparison above can fail: the same plug-in using its observations a
// cycle late (q̈ of the wrong cycle; q, q̇ too for ct, which reads no q̈) is
// told apart from the built-in by far more than 1e-12. Run in its own process
// (its controllers have the reference's names).
double RmsEOfRun(const std::string& args, const std::filesystem::path& out) {
  std::filesystem::remove_all(out);
  const tu::CliResult r = tu::RunCli(args + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = tu::ReadFile(out / "summary.json");
  // (No std::regex: GCC 12's -Wmaybe-uninitialized fires inside <regex> in
  // the sanitizer build.)
  const std::string key = "\"rms_e\": ";
  const size_t at = summary.find(key);
  EXPECT_NE(at, std::string::npos) << summary;
  return at == std::string::npos
             ? NAN
             : std::strtod(summary.c_str() + at + key.size(), nullptr);
}

TEST(ReferencePluginWrongTiming, IsToldApart) {
  const auto dir = tu::ScratchDir("plugin_wrong_timing");
  for (const auto& [builtin, plugin] :
       {std::pair{"ct", "ref-ct"},
        std::pair{"rfpt-maidcr", "ref-rfpt-maidcr"}}) {
    const std::string common = " -s disturbed --duration 2";
    const double want =
        RmsEOfRun(std::string("run -c ") + builtin + common, dir / "builtin");
    const double right = RmsEOfRun(
        std::string("--plugin ") + REF_PLUGIN + " run -c " + plugin + common,
        dir / "right");
    const double late =
        RmsEOfRun(std::string("--plugin ") + REF_WRONG_TIMING_PLUGIN +
                      " run -c " + plugin + common,
                  dir / "late");
    EXPECT_TRUE(Close("rms_e", right, want, 1e-12)) << plugin;
    EXPECT_FALSE(Close("rms_e", late, want, 1e-12)) << plugin;
  }
}

// §5's contract through the adapter: Compute again for the same cycle gives
// the same force and changes nothing; Reset goes back to before cycle 0.
TEST(PluginController, KeepsTheCycleContractAndResets) {
  LoadReference();
  const Scenario s = tu::ShippedScenario("disturbed");
  Episode first(s, MakeController(s, "ref-rfpt-maidcr"));
  std::vector<Observation> stream;
  for (int k = 0; k < 300; ++k) {
    Observation o(2);
    o.cycle = k;
    o.t = k * first.timestep();
    const NominalState nom = s.nominal.At(o.t);
    o.q = first.q();
    o.qd = first.qd();
    o.qdd_prev = first.last_realised_acceleration();
    o.q_nominal = nom.q;
    o.qd_nominal = nom.qd;
    o.qdd_nominal = nom.qdd;
    stream.push_back(o);
    first.Step();
  }
  auto c = MakeController(s, "ref-rfpt-maidcr");
  std::vector<AxisVector> forces;
  for (const Observation& o : stream) {
    const AxisVector once = c->Compute(o).force;
    const AxisVector twice = c->Compute(o).force;
    EXPECT_EQ(once, twice) << "cycle " << o.cycle;
    c->Advance();
    forces.push_back(once);
  }
  // Θ̂ moved (the modified AIDCR learns), and is reported.
  const std::span<const double> theta = c->theta_hat();
  const ParamVector theta0 = s.InitialModel();
  double moved = 0;
  for (size_t k = 0; k < theta.size(); ++k)
    moved += std::abs(theta[k] - theta0(static_cast<long>(k)));
  EXPECT_GT(moved, 0);
  c->Reset();
  for (size_t k = 0; k < stream.size(); ++k) {
    EXPECT_EQ(c->Step(stream[k]).force, forces[k])
        << "after Reset, cycle " << k;
  }
}

TEST(PluginRegistry, PluginsAreListedAfterTheBuiltInsWithTheirGains) {
  LoadReference();
  LoadReference();  // loading the same file again changes nothing
  const auto all = AllControllers();
  ASSERT_EQ(all.size(), 9u);
  EXPECT_EQ(all[7]->name, "ref-ct");
  EXPECT_FALSE(all[7]->builtin());
  EXPECT_FALSE(all[7]->identity.empty());
  EXPECT_EQ(all[8]->Defaults()["maidcr_alpha"], 5.0);
  EXPECT_EQ(ControllerNamed("ref-rfpt-maidcr").gains.size(),
            ControllerNamed("rfpt-maidcr").gains.size());
  // The tuner searches a plug-in's tunable gains like a built-in's.
  const Scenario s = tu::ShippedScenario("disturbed");
  EXPECT_EQ(s.GainsFor("ref-ct")["lambda"], 10.0);
  // Run ids: a built-in's are as they were; a plug-in's add its library.
  const RunIdHasher h("scenario", "model");
  EXPECT_NE(h.Id(1, "ref-ct", 0, 0), h.Id(1, "ct", 0, 0));
  EXPECT_EQ(h.Id(1, "ct", 0, 0), h.Id(1, "ct", 0, 0));
}

// ---- Through the CLI: loading, listing, refusals -------------------------

std::string Plugin(const char* path) {
  return std::string("--plugin ") + path + " ";
}

TEST(PluginCli, ListDescribeAndTheEnvironment) {
  tu::CliResult r = tu::RunCli(Plugin(REF_PLUGIN) + "list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ref-rfpt-maidcr"));
  EXPECT_THAT(r.out, HasSubstr(REF_PLUGIN));
  r = tu::RunCli("describe --json " + Plugin(REF_PLUGIN));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\"name\": \"ref-ct\""));
  EXPECT_THAT(r.out, HasSubstr(std::string("\"origin\": \"") + REF_PLUGIN));
  r = tu::RunCli("describe", std::string("RFPTBENCH_PLUGINS=:") + REF_PLUGIN +
                                 ":" + DUP_A_PLUGIN);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ref-ct: lambda"));
  EXPECT_THAT(r.out, HasSubstr("dup-ctrl: test_kp, test_kd"));
  // The same library twice (flag and environment) is loaded once.
  r = tu::RunCli(Plugin(REF_PLUGIN) + "list",
                 std::string("RFPTBENCH_PLUGINS=") + REF_PLUGIN);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// One line on stderr naming what is wrong, exit 2, nothing written.
void ExpectRefused(const std::string& args, const std::string& env,
                   const std::vector<std::string>& says) {
  const tu::CliResult r = tu::RunCli(args, env);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& s : says) EXPECT_THAT(r.err, HasSubstr(s)) << args;
}

TEST(PluginCli, EveryBrokenLibraryIsRefusedInOneLine) {
  ExpectRefused(Plugin("/nonexistent/x.so") + "list", "",
                {"/nonexistent/x.so", "no such file"});
  ExpectRefused(Plugin(NOT_A_LIBRARY_PLUGIN) + "list", "",
                {NOT_A_LIBRARY_PLUGIN, "not a loadable shared library"});
  ExpectRefused(
      Plugin(BAD_NO_SYMBOL_PLUGIN) + "list", "",
      {BAD_NO_SYMBOL_PLUGIN, "exports no symbol rfpt_plugin_controllers"});
  ExpectRefused(Plugin(BAD_ABI_PLUGIN) + "list", "",
                {BAD_ABI_PLUGIN, "ABI version 2", "version 1"});
  ExpectRefused(Plugin(BAD_DUP_BUILTIN_PLUGIN) + "list", "",
                {BAD_DUP_BUILTIN_PLUGIN, "\"ct\"", "built-in"});
  ExpectRefused(Plugin(DUP_A_PLUGIN) + Plugin(DUP_B_PLUGIN) + "list", "",
                {DUP_A_PLUGIN, DUP_B_PLUGIN, "\"dup-ctrl\""});
  ExpectRefused(Plugin(BAD_GAIN_MIN_MAX_PLUGIN) + "list", "",
                {BAD_GAIN_MIN_MAX_PLUGIN, "min 10 > max 1"});
  ExpectRefused(Plugin(BAD_GAIN_DEFAULT_PLUGIN) + "list", "",
                {BAD_GAIN_DEFAULT_PLUGIN, "has a default"});
  ExpectRefused(Plugin(BAD_GAIN_TUNE_PLUGIN) + "list", "",
                {BAD_GAIN_TUNE_PLUGIN, "outside its valid range"});
  ExpectRefused(Plugin(BAD_GAIN_NAME_PLUGIN) + "list", "",
                {BAD_GAIN_NAME_PLUGIN, "\"test.kd\"", "letters, digits"});
  // Through the environment, and on the subcommand.
  ExpectRefused("list", std::string("RFPTBENCH_PLUGINS=") + BAD_ABI_PLUGIN,
                {BAD_ABI_PLUGIN, "ABI version 2"});
  ExpectRefused("list " + Plugin(BAD_ABI_PLUGIN), "",
                {BAD_ABI_PLUGIN, "ABI version 2"});
}

TEST(PluginCli, CreateAndComputeFailuresStopTheRunWithTheirMessage) {
  const auto dir = tu::ScratchDir("plugin_failures");
  const std::string out = " --out " + (dir / "run").string();
  ExpectRefused(Plugin(CREATE_NULL_PLUGIN) +
                    "run -c create-null -s nominal --duration 0.1" + out,
                "", {"create-null", "refused: test plant not supported"});
  ExpectRefused(
      Plugin(COMPUTE_FAILS_PLUGIN) +
          "run -c compute-fails -s nominal --duration 0.1" + out,
      "", {"\"compute-fails\"", "cycle 100", "test failure at cycle 100"});
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "trace.csv"));
  // A non-finite force is a divergence, as for a built-in.
  const tu::CliResult r =
      tu::RunCli(Plugin(NAN_FORCE_PLUGIN) +
                 "run -c nan-force -s nominal --duration 0.1" + out);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.out + r.err, HasSubstr("diverged"));
}

// What a C++ plug-in lets escape from its functions (tests/plugins/
// throwing.cc: a std::exception or an int) stops the run as its failure, in
// one line with exit 2 and nothing written; so do messages of two lines and
// a create that fills err without its NUL (read as its 511 bytes).
TEST(PluginCli, WhatACxxPlugInThrowsStopsTheRunInOneLine) {
  const auto dir = tu::ScratchDir("plugin_throwing");
  const std::string args = Plugin(THROWING_PLUGIN) +
                           "run -c throwing -s nominal --duration 0.01 --out " +
                           tu::Arg(dir / "run");
  const std::string other = "not a std::exception";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"create", {"\"throwing\" refused to start", "thrown from create"}},
      {"create-int", {"\"throwing\" refused to start", other}},
      {"create-lines", {"refused to start: first line second line"}},
      {"reset", {"\"throwing\" failed in reset", "thrown from reset"}},
      {"compute", {"\"throwing\" failed at cycle 5", "thrown from compute"}},
      {"compute-int", {"\"throwing\" failed at cycle 5", other}},
      {"compute-lines", {"failed at cycle 5", "failed over two lines"}},
      {"advance",
       {"\"throwing\" failed in advance at cycle 7", "thrown from advance"}},
      {"advance-int", {"failed in advance at cycle 7", other}},
      {"create-fill", {"refused to start: " + std::string(511, 'x')}}};
  for (const auto& [mode, says] : cases) {
    SCOPED_TRACE(mode);
    ExpectRefused(args, "RFPT_TEST_THROW=" + mode, says);
    EXPECT_TRUE(!std::filesystem::exists(dir / "run") ||
                std::filesystem::is_empty(dir / "run"))
        << mode;
  }
  const tu::CliResult r = tu::RunCli(args, "RFPT_TEST_THROW=create-fill");
  EXPECT_THAT(r.err, Not(HasSubstr(std::string(512, 'x'))));
  // Without misbehaviour it runs.
  EXPECT_EQ(tu::RunCli(args).exit_code, 0);
}

// `list` gives each controller one line, even when a plug-in's description
// has line breaks (the throwing plug-in's has two).
TEST(PluginCli, ListShowsAPlugInsDescriptionOnOneLine) {
  const tu::CliResult r = tu::RunCli(Plugin(THROWING_PLUGIN) + "list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("test plug-in: a zero force, throwing as "
                               "$RFPT_TEST_THROW says"));
}

// plugin.hpp's Define<T>(name, description) for a controller without gains;
// what its Reset throws (plugin.hpp does not catch there) stops the run.
TEST(PluginCli, AnSdkControllerWithoutGains) {
  const auto dir = tu::ScratchDir("plugin_sdk_no_gains");
  tu::CliResult r = tu::RunCli(Plugin(SDK_NO_GAINS_PLUGIN) + "describe");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sdk-zero"));
  const std::string run = Plugin(SDK_NO_GAINS_PLUGIN) +
                          "run -c sdk-zero -s arm-nominal --duration 0.01 "
                          "--out " +
                          tu::Arg(dir / "run");
  r = tu::RunCli(run);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "summary.json"));
  ExpectRefused(run, "RFPT_TEST_THROW=reset",
                {"\"sdk-zero\" failed in reset", "sdk reset throws"});
}

TEST(PluginCli, ScenarioGainsOfAPlugInAreItsOwn) {
  const auto dir = tu::ScratchDir("plugin_gains");
  tu::CliResult r = tu::RunCli(
      Plugin(REF_PLUGIN) +
      "run -c ref-ct -s nominal --duration 0.1 --set gains.ref-ct.lambda=12 "
      "--out " +
      (dir / "a").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ExpectRefused(Plugin(REF_PLUGIN) +
                    "run -c ref-ct -s nominal --duration 0.1 --set "
                    "gains.ref-ct.sl_KD=1 --out " +
                    (dir / "b").string(),
                "", {"sl_KD"});
  ExpectRefused(Plugin(REF_PLUGIN) +
                    "run -c ref-ct -s nominal --duration 0.1 --set "
                    "gains.ref-ct.lambda=-1 --out " +
                    (dir / "b").string(),
                "", {"lambda", "must be positive"});
}

// A sweep names its plug-ins (relative to the sweep file); a rebuilt plug-in
// (other bytes, same path) makes other runs: the old store is not resumed.
TEST(PluginCli, ARebuiltPlugInResumesNoStaleRuns) {
  const auto dir = tu::ScratchDir("plugin_sweep");
  std::filesystem::copy_file(REF_PLUGIN, dir / "ref.so");
  tu::WriteFile(dir / "s.toml",
                "plugins = [\"ref.so\"]\n"
                "scenario = \"nominal\"\n"
                "controllers = [\"ref-ct\", \"ct\"]\n"
                "replicates = 2\nduration = 0.05\n"
                "[[axis]]\nkey = \"gains.lambda\"\nvalues = [8.0, 12.0]\n");
  const std::string cmd = "sweep " + (dir / "s.toml").string() + " --db " +
                          (dir / "s.sqlite").string();
  tu::CliResult r = tu::RunCli(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("8 runs, 0 already in"));
  r = tu::RunCli(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("8 runs, 8 already in"));
  {  // "rebuilt": other bytes at the same path
    std::ofstream lib(dir / "ref.so", std::ios::binary | std::ios::app);
    lib << '\0';
  }
  // The sweep's runs are other runs now: its store is refused, not resumed.
  ExpectRefused(cmd, "", {"s.sqlite", "other runs"});
  r = tu::RunCli("sweep " + (dir / "s.toml").string() + " --db " +
                 (dir / "rebuilt.sqlite").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("8 runs, 0 already in"));
  // A sweep's plug-in that is not there names the key and the file.
  tu::WriteFile(dir / "t.toml",
                "plugins = [\"missing.so\"]\nscenario = \"nominal\"\n"
                "controllers = [\"ct\"]\n");
  ExpectRefused("sweep " + (dir / "t.toml").string() + " --db " +
                    (dir / "t.sqlite").string(),
                "", {"plugins", "missing.so", "no such file"});
  EXPECT_FALSE(std::filesystem::exists(dir / "t.sqlite"));
}

}  // namespace
}  // namespace rfpt
