// Sweeps (method §10): the statistics on hand-computed cases, the sweep file's
// schema, the canonical order, run ids and shards, and the SQLite store.
#include "sweep/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <csignal>
#include <limits>
#include <map>
#include <set>

#include "control/registry.h"
#include "experiment/hash.h"
#include "experiment/load_scenario.h"
#include "io/data_dir.h"
#include "io/report.h"
#include "sim/stop.h"
#include "sweep/run_sweep.h"
#include "sweep/stats.h"
#include "sweep/store.h"
#include "sweep/sweep_report.h"
#include "test_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SweepStats, QuantilesMedianIqmAndCvarByHand) {
  EXPECT_EQ(Median({3, 1, 2}), 2);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(SortedQuantile({1, 2, 3, 4, 5}, 0.25), 2);
  EXPECT_DOUBLE_EQ(SortedQuantile({0, 10}, 0.975), 9.75);
  // IQM of 1..8: drop 2 at each end, mean of 3, 4, 5, 6.
  EXPECT_EQ(InterquartileMean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);
  // n = 5: ⌊5/4⌋ = 1 dropped at each end: mean of 2, 3, 100.
  EXPECT_EQ(InterquartileMean({1, 2, 3, 100, 1000}), 35);
  EXPECT_EQ(InterquartileMean({1, 2, 3, 100}), 2.5);  // ⌊4/4⌋ = 1 each end
  // CVaR₀.₉ of 1..10: the worst ⌈0.1 · 10⌉ = 1 value; of 1..20: 19, 20.
  std::vector<double> ten, twenty;
  for (int i = 1; i <= 20; ++i) {
    if (i <= 10) ten.push_back(i);
    twenty.push_back(i);
  }
  EXPECT_EQ(ConditionalValueAtRisk(ten, 0.9), 10);
  EXPECT_EQ(ConditionalValueAtRisk(twenty, 0.9), 19.5);
  EXPECT_EQ(ConditionalValueAtRisk({5}, 0.9), 5);
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_TRUE(std::isnan(InterquartileMean({})));
}

TEST(SweepStats, BootstrapIntervalByHand) {
  // One value: every resample's mean is it.
  EXPECT_EQ(BootstrapMeanInterval({0.25}, 2000, 0, "x"),
            std::make_pair(0.25, 0.25));
  // {0, 1}: a resample's mean is 0, ½ or 1 with probability ¼, ½, ¼, so the
  // 2.5 % and 97.5 % quantiles of 2000 of them are 0 and 1.
  const auto [lo, hi] = BootstrapMeanInterval({0, 1}, 2000, 0, "x");
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 1);
  // Reproducible from its stream; another stream, another (equally valid)
  // interval of a larger sample.
  std::vector<double> v;
  for (int i = 0; i < 30; ++i) v.push_back(i % 7);
  EXPECT_EQ(BootstrapMeanInterval(v, 2000, 0, "a"),
            BootstrapMeanInterval(v, 2000, 0, "a"));
  const auto [a_lo, a_hi] = BootstrapMeanInterval(v, 2000, 0, "a");
  EXPECT_LT(a_lo, Mean(v));
  EXPECT_GT(a_hi, Mean(v));
  // The mean's standard error is σ/√n ≈ 2.0/√30 ≈ 0.37: the interval spans
  // about ±1.96 of it.
  EXPECT_NEAR(a_hi - a_lo, 2 * 1.96 * 0.37, 0.3);
}

TEST(SweepStats, ProbabilityOfImprovementCountsTiesHalfAndDivergenceWorst) {
  EXPECT_EQ(ProbabilityOfImprovement({1, 2, 3, 4}, {2, 2, 2, 2}), 0.375);
  EXPECT_EQ(ProbabilityOfImprovement({1, kInf}, {kInf, kInf}), 0.75);
  EXPECT_TRUE(std::isnan(ProbabilityOfImprovement({}, {})));
  const auto [lo, hi] =
      BootstrapImprovementInterval({1, 1, 1}, {2, 2, 2}, 2000, 0, "p");
  EXPECT_EQ(lo, 1);
  EXPECT_EQ(hi, 1);
}

TEST(SweepHash, Fnv1a128KnownVector) {
  Fnv128 h;
  h.Bytes("a");
  EXPECT_EQ(h.Hex(), "d228cb696f1a8caf78912b704e4a8964");
  EXPECT_NE(Fnv128().Add("ab").Add("c").Hex(),
            Fnv128().Add("a").Add("bc").Hex());
}

std::filesystem::path WriteSweep(const std::string& name,
                                 const std::string& text) {
  const auto dir = tu::ScratchDir("sweep_" + name);
  return tu::WriteFile(dir / (name + ".toml"), text);
}

constexpr const char* kSmallSweep = R"(
scenario = "disturbed"
controllers = ["pd", "rfpt"]
replicates = 3
seed = 5
duration = 0.2
[[axis]]
key = "gains.lambda"
values = [8.0, 12]
[[axis]]
key = "sensor.noise_q"
range = { from = 1e-6, to = 1e-4, count = 3, spacing = "log" }
)";

TEST(Sweep, CanonicalOrderCellsAndSeeds) {
  const ResolvedSweep sweep(LoadSweepFile(WriteSweep("order", kSmallSweep)),
                            kDefaultMaxCycles);
  const SweepSpec& spec = sweep.spec();
  EXPECT_EQ(spec.cells(), 6);
  ASSERT_EQ(sweep.runs().size(), 36u);
  // The range's ends exactly as written, the middle on the log scale.
  EXPECT_EQ(*spec.axes[1].values[0].number, 1e-6);
  EXPECT_NEAR(*spec.axes[1].values[1].number, 1e-5, 1e-20);
  EXPECT_EQ(*spec.axes[1].values[2].number, 1e-4);
  EXPECT_EQ(spec.axes[0].values[1].toml, "12");  // an integer stays one
  // index = (cell · R + r) · C + c; the first axis varies slowest.
  const SweepRun& r = sweep.runs()[(4 * 3 + 2) * 2 + 1];
  EXPECT_EQ(r.cell, 4);
  EXPECT_EQ(r.replicate, 2);
  EXPECT_EQ(r.controller, "rfpt");
  EXPECT_EQ(r.seed, 7u);  // seed 5 + r
  EXPECT_EQ(sweep.CellValues(4), (std::vector<int>{1, 1}));
  EXPECT_EQ(r.scenario->GainsFor("rfpt")["lambda"], 12.0);
  EXPECT_EQ(r.scenario->sensor.noise_q(0), *spec.axes[1].values[1].number);
  EXPECT_EQ(r.scenario->duration, 0.2);
  EXPECT_EQ(r.scenario->replicate, 2u);
}

TEST(Sweep, RunIdsAreStableDistinctAndFollowTheResolvedScenario) {
  const auto file = WriteSweep("ids", kSmallSweep);
  const ResolvedSweep a(LoadSweepFile(file), kDefaultMaxCycles);
  const ResolvedSweep b(LoadSweepFile(file), kDefaultMaxCycles);
  std::set<std::string> ids;
  for (size_t i = 0; i < a.runs().size(); ++i) {
    EXPECT_EQ(a.runs()[i].id, b.runs()[i].id);
    EXPECT_EQ(a.runs()[i].id.size(), 32u);
    ids.insert(a.runs()[i].id);
  }
  EXPECT_EQ(ids.size(), a.runs().size());
  EXPECT_EQ(a.hash(), b.hash());
  // A comment or another layout of the file changes nothing; another value
  // changes the runs of its cells only.
  const ResolvedSweep commented(
      LoadSweepFile(
          WriteSweep("ids2", std::string("# a comment\n") + kSmallSweep)),
      kDefaultMaxCycles);
  EXPECT_EQ(commented.hash(), a.hash());
  std::string text = kSmallSweep;
  text = tu::ReplaceOnce(text, "values = [8.0, 12]", "values = [8.0, 13]");
  const ResolvedSweep other(LoadSweepFile(WriteSweep("ids3", text)),
                            kDefaultMaxCycles);
  EXPECT_NE(other.hash(), a.hash());
  for (size_t i = 0; i < a.runs().size(); ++i) {
    EXPECT_EQ(a.runs()[i].id == other.runs()[i].id, a.runs()[i].cell < 3) << i;
  }
}

TEST(Sweep, ShardsPartitionTheRuns) {
  const ResolvedSweep sweep(LoadSweepFile(WriteSweep("shards", kSmallSweep)),
                            kDefaultMaxCycles);
  for (int n = 1; n <= 7; ++n) {
    std::vector<int> seen(sweep.runs().size(), 0);
    for (int k = 0; k < n; ++k) {
      for (const SweepRun* r : sweep.Shard(k, n)) {
        EXPECT_EQ(r->index % n, k);
        ++seen[static_cast<size_t>(r->index)];
      }
    }
    for (const int s : seen) EXPECT_EQ(s, 1) << "n = " << n;
  }
  EXPECT_EQ(ParseShard("2/4"), std::make_pair(2, 4));
  for (const char* bad : {"4/4", "-1/2", "1", "a/b", "1/0", "1/2/3", ""}) {
    EXPECT_THROW(ParseShard(bad), std::invalid_argument) << bad;
  }
}

TEST(Sweep, BadFilesNameFileLineAndKey) {
  struct Case {
    std::string text, message;
  } cases[] = {
      {"controllers = \"all\"\n", "scenario: missing"},
      {"scenario = \"windy\"\ncontrollers = \"all\"\n",
       "scenario: unknown scenario \"windy\""},
      {"scenario = \"nominal\"\ncontrollers = [\"pd\", \"bogus\"]\n",
       ":2: controllers: unknown controller \"bogus\""},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\nreplicates = 0\n",
       ":3: replicates: must be in [1,"},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\nreplicats = 2\n",
       ":3: replicats: unknown key"},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\n[[axis]]\nkey = "
       "\"gains.lambda\"\n",
       "axis[0]: give either values = [...] or range"},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\n[[axis]]\nkey = "
       "\"x\"\nrange = { from = 0.0, to = 1.0, count = 3, spacing = \"log\" "
       "}\n",
       "axis[0].range: a log range needs from > 0"},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\n[[axis]]\nkey = "
       "\"x\"\nrange = { from = 0.0, to = 1.0 }\n",
       "axis[0].range.count: missing"},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\n[[axis]]\nkey = "
       "\"x\"\nvalues = [1.0]\n[[axis]]\nkey = \"x\"\nvalues = [2.0]\n",
       "axis[1].key: \"x\" is already an axis"},
      {"scenario = \"nominal\"\ncontrollers = \"all\"\nduration = -1.0\n",
       ":3: duration: must be > 0"},
  };
  for (const Case& c : cases) {
    const auto file = WriteSweep("bad", c.text);
    try {
      LoadSweepFile(file);
      ADD_FAILURE() << "parsed: " << c.text;
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("bad.toml"), HasSubstr(c.message)))
          << c.text;
    }
  }
  // A value the scenario refuses names the sweep, the cell and the value.
  const auto file = WriteSweep("badvalue", R"(scenario = "nominal"
controllers = ["pd"]
[[axis]]
key = "sensor.noise_q"
values = [1e-6, -1.0]
)");
  try {
    ResolvedSweep(LoadSweepFile(file), kDefaultMaxCycles);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("badvalue.toml: cell 1"),
                                HasSubstr("sensor.noise_q = -1.0"),
                                HasSubstr("must be ≥ 0")));
  }
}

// Array elements of a scenario are reachable as --set and axis keys.
TEST(Sweep, AxisKeysReachArrayElements) {
  const auto file = WriteSweep("array", R"(scenario = "impulse"
controllers = ["pd"]
[[axis]]
key = "disturbance.1.t0"
values = [5.0]
)");
  const ResolvedSweep sweep(LoadSweepFile(file), kDefaultMaxCycles);
  EXPECT_EQ(sweep.runs()[0].scenario->disturbance_terms.at(1).t0, 5.0);
  const auto bad = WriteSweep("array_bad", R"(scenario = "impulse"
controllers = ["pd"]
[[axis]]
key = "disturbance.9.t0"
values = [5.0]
)");
  EXPECT_THROW(ResolvedSweep(LoadSweepFile(bad), kDefaultMaxCycles),
               ScenarioError);
}

// The message of the ScenarioError that parsing `text` as bad.toml throws.
std::string ParseError(const std::string& text) {
  try {
    LoadSweepFile(WriteSweep("bad", text));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(parsed)";
}

std::string RangeAxis(const std::string& key, long count) {
  return "[[axis]]\nkey = \"" + key +
         "\"\nrange = { from = 1.0, to = 2.0, count = " +
         std::to_string(count) + " }\n";
}

// Issue 24, bug 3: the product of the axes overflowed a long (3.1e20 cells
// read as 2, 65536⁴ as 0); the size is refused, named, before anything runs.
TEST(Sweep, SizeBeyondTheCapsIsRefusedWithoutOverflow) {
  const std::string head = "scenario = \"nominal\"\ncontrollers = [\"pd\"]\n";
  std::string five = head;
  for (const long n : {28174, 12301, 10223, 6709, 13193})
    five += RangeAxis("sensor.noise_q" + std::to_string(n), n);
  EXPECT_THAT(ParseError(five),
              AllOf(HasSubstr("bad.toml"), HasSubstr(": 3.1e+20 runs ("),
                    HasSubstr("3.1e+20 cells × 1 replicates × 1 controllers"),
                    HasSubstr("more than the 10000000")));
  std::string four = head;
  for (int a = 0; a < 4; ++a)
    four += RangeAxis("sensor.noise_q" + std::to_string(a), 65536);
  EXPECT_THAT(ParseError(four), HasSubstr(": 1.8e+19 runs ("));
  // Within a long, beyond the runs' cap: 7 controllers × 2 · 10⁶ cells.
  const std::string all = "scenario = \"nominal\"\ncontrollers = \"all\"\n";
  EXPECT_THAT(ParseError(all + RangeAxis("a", 2000) + RangeAxis("b", 1000)),
              HasSubstr(": 14000000 runs (2000000 cells × 1 replicates × 7 "
                        "controllers), more than"));
  // Within it, beyond what is resolved before the first run.
  EXPECT_THAT(ParseError(head + RangeAxis("a", 20001)),
              HasSubstr(": 20001 cells, each loaded and checked before the "
                        "first run, more than the 20000"));
  EXPECT_THAT(ParseError(all + "replicates = 6\n" + RangeAxis("a", 20000)),
              HasSubstr(": 120000 scenarios (20000 cells × 6 replicates × 7 "
                        "controllers) held in memory from the start, more "
                        "than the 100000"));
  EXPECT_EQ(ParseError(all + "replicates = 5\n" + RangeAxis("a", 20000)),
            "(parsed)");
  // By hand, beyond a long: saturated, not wrapped.
  SweepSpec spec;
  spec.controllers = {"pd", "ct"};
  for (int a = 0; a < 4; ++a)
    spec.axes.push_back({"k", std::vector<SweepValue>(65536), false, 0});
  EXPECT_EQ(spec.cells(), std::numeric_limits<long>::max());
  EXPECT_EQ(spec.runs(), std::numeric_limits<long>::max());
  spec.axes.resize(3);
  EXPECT_EQ(spec.cells(), 65536L * 65536 * 65536);
  EXPECT_EQ(spec.runs(), 65536L * 65536 * 65536 * 2);
  spec.replicates = 1 << 20;  // 2⁴⁸ · 2²⁰ · 2 = 2⁶⁹
  EXPECT_EQ(spec.runs(), std::numeric_limits<long>::max());
}

// Issue 24, bug 4: two cells of one scenario gave one run id twice (a sweep
// that never completes); refused when parsed, naming the values or the keys.
TEST(Sweep, RepeatedValuesAndOneKeyTwiceAreRefused) {
  const std::string head =
      "scenario = \"impulse\"\ncontrollers = [\"pd\"]\n[[axis]]\n";
  EXPECT_THAT(ParseError(head + "key = \"sensor.noise_q\"\n"
                                "values = [5.0, 5.0]\n"),
              HasSubstr("bad.toml:5: axis[0].values: 5.0 is there twice "
                        "(values[0] and values[1])"));
  // 5 and 5.0 are one number; the earliest repeat is named.
  EXPECT_THAT(ParseError(head + "key = \"sensor.noise_q\"\n"
                                "values = [1.0, 7.0, 5, 7.0, 5.0]\n"),
              HasSubstr("7.0 is there twice (values[1] and values[3])"));
  EXPECT_THAT(ParseError(head + "key = \"sensor.qdd\"\n"
                                "values = [\"difference\", \"x\", "
                                "\"difference\"]\n"),
              HasSubstr("is there twice (values[0] and values[2])"));
  EXPECT_THAT(ParseError(head + "key = \"sensor.noise_q\"\n"
                                "range = { from = 5, to = 5, count = 3 }\n"),
              HasSubstr("bad.toml:5: axis[0].range: gives 5.0 twice (values 0 "
                        "and 1 of 3)"));
  // The override code reads 01 as element 1.
  const std::string aliased = head +
                              "key = \"disturbance.1.t0\"\n"
                              "values = [0.01]\n"
                              "[[axis]]\n"
                              "key = \"disturbance.01.t0\"\n"
                              "values = [0.03]\n";
  EXPECT_THAT(ParseError(aliased),
              HasSubstr("bad.toml:6: axis[1].key: \"disturbance.01.t0\" is "
                        "already an axis (axis[0], spelled "
                        "\"disturbance.1.t0\")"));
  EXPECT_THAT(ParseError(head + "key = \"sensor.noise_q\"\nvalues = [1.0]\n"
                                "[[axis]]\nkey = \"sensor.noise_q\"\n"
                                "values = [2.0]\n"),
              HasSubstr("axis[1].key: \"sensor.noise_q\" is already an axis "
                        "(axis[0])"));
  // Distinct elements, and a last part of digits (a table key), stay apart.
  EXPECT_EQ(ParseError(head + "key = \"disturbance.0.t0\"\nvalues = [1.0]\n" +
                       "[[axis]]\nkey = \"disturbance.10.t0\"\n" +
                       "values = [2.0]\n[[axis]]\nkey = \"x.1\"\n" +
                       "values = [2.0]\n[[axis]]\nkey = \"x.01\"\n" +
                       "values = [2.0]\n"),
            "(parsed)");
}

// Issue 24: an axis that changes no run gave every cell the same numbers
// under another id; one that changes nothing for some controllers warns.
TEST(Sweep, AxesThatChangeNoRunAreRefusedOrWarned) {
  const auto dir = tu::ScratchDir("sweep_idle");
  tu::WriteFile(dir / "tuned" / "pd.toml", "[gains.pd]\nlambda = 42.5\n");
  tu::WriteFile(
      dir / "own.toml",
      "model = \"m.xml\"\nduration = 1.0\n[gains.pd]\nlambda = 3.0\n");
  const auto parse = [&](const std::string& text) {
    return LoadSweepFile(tu::WriteFile(dir / "idle.toml", text));
  };
  const auto error = [&](const std::string& text) -> std::string {
    try {
      parse(text);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "(parsed)";
  };
  const std::string lambda =
      "[[axis]]\nkey = \"gains.lambda\"\nvalues = [8.0, 12.0]\n";
  EXPECT_THAT(error("scenario = \"nominal\"\ncontrollers = [\"pd\"]\nseed = "
                    "5\n[[axis]]\nkey = \"seed\"\nvalues = [1, 2]\n"),
              HasSubstr("idle.toml:4: axis[0].key: \"seed\" changes no run: "
                        "the sweep's seed = 5 sets every run's seed"));
  EXPECT_THAT(error("scenario = \"nominal\"\ncontrollers = [\"pd\"]\nduration "
                    "= 1.0\n[[axis]]\nkey = \"duration\"\nvalues = [2, 3]\n"),
              HasSubstr("axis[0].key: \"duration\" changes no run: the "
                        "sweep's duration = 1.0"));
  EXPECT_THAT(
      error("scenario = \"nominal\"\ncontrollers = [\"pd\"]\ngains = "
            "\"tuned\"\n" +
            lambda),
      HasSubstr("idle.toml:4: axis[0].key: \"gains.lambda\" changes no run "
                "(pd: the tuned gains set gains.pd.lambda)"));
  EXPECT_THAT(
      error("scenario = \"nominal\"\ncontrollers = [\"pd\", \"ct\"]\n" +
            lambda + "[[axis]]\nkey = \"gains.pd.lambda\"\nvalues = [1.0]\n" +
            "[[axis]]\nkey = \"gains.ct.lambda\"\nvalues = [1.0]\n"),
      HasSubstr("\"gains.lambda\" changes no run (pd: axis[1] sets "
                "gains.pd.lambda; ct: axis[2] sets gains.ct.lambda)"));
  EXPECT_THAT(error("scenario = \"nominal\"\ncontrollers = [\"pd\", \"ct\"]\n"
                    "[[axis]]\nkey = \"gains.aidcr_gamma\"\nvalues = [50.0, "
                    "100.0]\n"),
              HasSubstr("\"gains.aidcr_gamma\" changes no run (pd: it has no "
                        "aidcr_gamma; ct: it has no aidcr_gamma)"));
  EXPECT_THAT(
      error("scenario = \"own.toml\"\ncontrollers = [\"pd\"]\n" + lambda),
      HasSubstr("(pd: the scenario sets gains.pd.lambda)"));
  EXPECT_THAT(error("scenario = \"nominal\"\ncontrollers = [\"ct\"]\n[[axis]]\n"
                    "key = \"gains.pd.lambda\"\nvalues = [1.0, 2.0]\n"),
              HasSubstr("\"gains.pd.lambda\" changes no run: pd is not one of "
                        "the sweep's controllers"));
  // Some controllers still vary: a warning, one line naming the others.
  const SweepSpec some = parse(
      "scenario = \"nominal\"\ncontrollers = [\"pd\", \"rfpt\"]\n"
      "gains = \"tuned\"\n" +
      lambda);
  ASSERT_EQ(some.warnings.size(), 1u);
  EXPECT_THAT(some.warnings[0],
              AllOf(HasSubstr("idle.toml:4: axis[0].key: \"gains.lambda\" "
                              "changes nothing for some controllers (pd: the "
                              "tuned gains set gains.pd.lambda)"),
                    ::testing::Not(HasSubstr("rfpt"))));
  EXPECT_TRUE(parse("scenario = \"nominal\"\ncontrollers = [\"pd\"]\n" + lambda)
                  .warnings.empty());
  // The seed as an axis without the sweep's own seed is a fair axis.
  EXPECT_TRUE(parse("scenario = \"nominal\"\ncontrollers = [\"pd\"]\n[[axis]]\n"
                    "key = \"seed\"\nvalues = [1, 2]\n")
                  .warnings.empty());
}

// Issue 24: resolving many cells takes a while; a signal stops it.
TEST(Sweep, ResolvingStopsOnASignal) {
  const SweepSpec spec = LoadSweepFile(WriteSweep("stop", kSmallSweep));
  RequestStopForTest(SIGTERM);
  try {
    ResolvedSweep sweep(spec, kDefaultMaxCycles);
    ADD_FAILURE() << "resolved " << sweep.runs().size() << " runs";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
  }
  RequestStopForTest(0);
  EXPECT_EQ(ResolvedSweep(spec, kDefaultMaxCycles).runs().size(), 36u);
}

// gains = "…" puts tuned gains into every cell, and into the run ids.
TEST(Sweep, TunedGainsEnterEveryCellAndTheIds) {
  const auto dir = tu::ScratchDir("sweep_gains");
  tu::WriteFile(dir / "tuned" / "pd.toml", "[gains.pd]\nlambda = 42.5\n");
  const std::string text = R"(scenario = "disturbed"
controllers = ["pd", "rfpt"]
[[axis]]
key = "sensor.noise_q"
values = [0.0, 1e-6]
)";
  const auto plain = tu::WriteFile(dir / "plain.toml", text);
  const auto tuned =
      tu::WriteFile(dir / "tuned.toml", "gains = \"tuned\"\n" + text);
  const ResolvedSweep a(LoadSweepFile(plain), kDefaultMaxCycles);
  const ResolvedSweep b(LoadSweepFile(tuned), kDefaultMaxCycles);
  ASSERT_EQ(a.runs().size(), b.runs().size());
  for (size_t i = 0; i < b.runs().size(); ++i) {
    const SweepRun& r = b.runs()[i];
    const double lambda = r.scenario->GainsFor(r.controller)["lambda"];
    EXPECT_EQ(lambda, r.controller == "pd" ? 42.5 : 10.0) << r.controller;
    EXPECT_NE(r.id, a.runs()[i].id);  // another run, another id
  }
  const auto missing =
      tu::WriteFile(dir / "missing.toml", "gains = \"nowhere\"\n" + text);
  try {
    LoadSweepFile(missing);
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("gains"));
  }
}

StoreHeader Header(const std::string& hash) {
  StoreHeader h;
  h.name = "t";
  h.hash = hash;
  h.spec_json = "{}";
  h.tool_version = "test";
  h.axis_keys = {"sensor.noise_q", "sensor.qdd"};
  h.runs_expected = 4;
  return h;
}

StoreRun Row(const std::string& id, long index, double rms) {
  StoreRun r;
  r.run_id = id;
  r.run_index = index;
  r.cell = index / 2;
  r.controller = index % 2 == 0 ? "pd" : "rfpt";
  r.replicate = 0;
  r.seed = 3;
  r.axis_values = {1e-6, std::string("difference")};
  r.status = "finished";
  r.metrics.assign(MetricNames().size(), rms);
  r.metrics[1] = std::nan("");  // stored as NULL, read back as NaN
  r.wall_s = 0.5;
  return r;
}

// A list of scenarios is the first axis: cells scenario-major, each cell's
// runs those of a sweep of that scenario alone (the same ids), so a store of
// a one-scenario sweep is the part of the list's store it covers.
TEST(SweepScenarios, AListIsTheFirstAxisWithTheRunsOfEachScenarioAlone) {
  constexpr const char* kAxis = R"(
controllers = ["pd", "rfpt"]
replicates = 2
seed = 4
duration = 0.2
[[axis]]
key = "sensor.noise_q"
values = [0.0, 1e-5]
)";
  const ResolvedSweep list(
      LoadSweepFile(
          WriteSweep("scenario_list", std::string("scenario = [\"nominal\", "
                                                  "\"noise\"]\n") +
                                          kAxis)),
      kDefaultMaxCycles);
  const SweepSpec& spec = list.spec();
  ASSERT_TRUE(spec.scenario_axis);
  ASSERT_EQ(spec.axes.size(), 2u);
  EXPECT_EQ(spec.axes[0].key, "scenario");
  EXPECT_EQ(spec.axes[0].values[1].toml, "noise");
  EXPECT_FALSE(spec.axes[0].values[1].number.has_value());
  EXPECT_EQ(spec.scenario, "nominal, noise");
  EXPECT_EQ(spec.cells(), 4);
  ASSERT_EQ(list.runs().size(), 16u);
  EXPECT_EQ(list.CellValues(2), (std::vector<int>{1, 0}));
  EXPECT_EQ(list.runs()[0].scenario->name, "nominal");
  EXPECT_EQ(list.runs()[15].scenario->name, "noise");
  EXPECT_EQ(list.runs()[15].scenario->sensor.noise_q(0), 1e-5);
  EXPECT_EQ(StoreHeaderOf(list).axis_keys,
            (std::vector<std::string>{"scenario", "sensor.noise_q"}));
  EXPECT_THAT(list.Json(), AllOf(HasSubstr("\"scenario\": \"nominal, noise\""),
                                 HasSubstr("\"scenarios\": [")));
  for (const char* name : {"nominal", "noise"}) {
    const ResolvedSweep alone(
        LoadSweepFile(
            WriteSweep(std::string("scenario_alone_") + name,
                       std::string("scenario = \"") + name + "\"\n" + kAxis)),
        kDefaultMaxCycles);
    EXPECT_FALSE(alone.spec().scenario_axis);
    ASSERT_EQ(alone.spec().axes.size(), 1u);  // a single name: no axis
    ASSERT_EQ(alone.runs().size(), 8u);
    const size_t offset = name == std::string("noise") ? 8 : 0;
    for (size_t i = 0; i < 8; ++i) {
      EXPECT_EQ(alone.runs()[i].id, list.runs()[offset + i].id) << name << i;
      EXPECT_EQ(alone.runs()[i].seed, list.runs()[offset + i].seed);
    }
  }
}

TEST(SweepScenarios, NamedSetsExpandAndRepeatsAreRefused) {
  const SweepSpec set = LoadSweepFile(WriteSweep(
      "scenario_set", "scenario = \"robustness\"\ncontrollers = [\"pd\"]\n"));
  EXPECT_TRUE(set.scenario_axis);
  EXPECT_EQ(set.scenarios, ScenarioSet("robustness"));
  EXPECT_EQ(set.cells(), static_cast<long>(ScenarioSet("robustness").size()));
  const SweepSpec mixed = LoadSweepFile(WriteSweep(
      "scenario_mixed",
      "scenario = [\"disturbed\", \"robustness\"]\ncontrollers = [\"pd\"]\n"));
  ASSERT_EQ(mixed.scenarios.size(), ScenarioSet("robustness").size() + 1);
  EXPECT_EQ(mixed.scenarios[0], "disturbed");
  EXPECT_EQ(mixed.scenarios[1], ScenarioSet("robustness")[0]);

  struct Case {
    std::string scenario, message;
  } cases[] = {
      {"[\"noise\", \"noise\"]",
       "scenario: \"noise\" is there twice (by name and by name)"},
      {"[\"noise\", \"robustness\"]",
       "\"noise\" is there twice (by name and through \"robustness\")"},
      {"[]",
       "scenario: expected a scenario name or .toml path, or a "
       "non-empty array"},
      {"[\"nominal\", \"windy\"]", "scenario: unknown scenario \"windy\""},
      {"[\"nominal\", 3]", "scenario[1]: expected a string"},
  };
  for (const Case& c : cases) {
    const auto file =
        WriteSweep("scenario_bad",
                   "scenario = " + c.scenario + "\ncontrollers = [\"pd\"]\n");
    try {
      LoadSweepFile(file);
      ADD_FAILURE() << "parsed: " << c.scenario;
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("scenario_bad.toml:1:"),
                                  HasSubstr(c.message)))
          << c.scenario;
    }
  }
  const auto axis = WriteSweep("scenario_axis_key", R"(scenario = "nominal"
controllers = ["pd"]
[[axis]]
key = "scenario"
values = ["noise"]
)");
  try {
    LoadSweepFile(axis);
    ADD_FAILURE() << "parsed an axis of key scenario";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("axis[0].key: \"scenario\" is not a scenario key"));
  }
}

// Every shipped sweep resolves; the leaderboard sweeps of a plant hold every
// shipped scenario of that plant (its model file) and no other, every
// controller and 10 replicates (the -quick ones 3).
TEST(SweepScenarios, ShippedSweepsResolveAndLeaderboardsCoverTheirPlant) {
  std::map<std::string, std::set<std::string>> by_model;  // stem → scenarios
  for (const std::string& name : ShippedScenarioNames()) {
    const Scenario s = LoadScenarioFile(ResolveScenario(name));
    by_model[s.plant->path().stem().string()].insert(name);
  }
  int boards = 0;
  for (const std::string& name : ShippedSweepNames()) {
    const ResolvedSweep sweep(LoadSweepFile(ResolveSweepFile(name)),
                              kDefaultMaxCycles);
    EXPECT_GT(sweep.runs().size(), 0u) << name;
    if (!name.starts_with("leaderboard-")) continue;
    ++boards;
    std::string plant = name.substr(std::string("leaderboard-").size());
    const bool quick = plant.ends_with("-quick");
    if (quick) plant.resize(plant.size() - std::string("-quick").size());
    // "<plant>-lqr": the plant's board on the shipped lqr-tuned gains.
    const bool lqr = plant.ends_with("-lqr");
    if (lqr) plant.resize(plant.size() - std::string("-lqr").size());
    const SweepSpec& spec = sweep.spec();
    EXPECT_TRUE(spec.scenario_axis) << name;
    EXPECT_EQ(
        std::set<std::string>(spec.scenarios.begin(), spec.scenarios.end()),
        by_model[plant])
        << name;
    EXPECT_EQ(spec.controllers.size(), AllControllers().size()) << name;
    EXPECT_EQ(spec.replicates, quick ? 3 : 10) << name;
    if (lqr) {
      EXPECT_TRUE(spec.gains.ends_with("scenarios/tuned/lqr")) << spec.gains;
    } else {
      EXPECT_TRUE(spec.gains.empty()) << name;  // the scenarios' own gains
    }
  }
  EXPECT_EQ(boards, 6);
}

TEST(SweepStore, InsertsReadsBackAndRefusesConflicts) {
  const auto dir = tu::ScratchDir("store");
  const auto file = dir / "s.sqlite";
  {
    SweepStore store(file, Header("h1"));
    EXPECT_TRUE(store.Insert(Row("a", 0, 0.1)));
    EXPECT_TRUE(store.Insert(Row("b", 1, 0.2)));
    EXPECT_FALSE(store.Insert(Row("a", 0, 0.1)));  // the same again: no-op
    StoreRun timing = Row("a", 0, 0.1);
    timing.wall_s = 9;  // timing is not a result
    EXPECT_FALSE(store.Insert(timing));
    try {
      store.Insert(Row("a", 0, 0.3));
      ADD_FAILURE();
    } catch (const StoreError& e) {
      EXPECT_THAT(e.what(),
                  AllOf(HasSubstr("s.sqlite"), HasSubstr("run a (pd, cell 0"),
                        HasSubstr("other numbers")));
    }
    // All or nothing.
    EXPECT_THROW(store.InsertAll({Row("c", 2, 0.1), Row("b", 1, 0.5)}),
                 StoreError);
    EXPECT_EQ(store.RunIds(), (std::set<std::string>{"a", "b"}));
  }
  const SweepStore reopened(file);
  EXPECT_EQ(reopened.header().axis_keys, Header("").axis_keys);
  EXPECT_EQ(reopened.header().runs_expected, 4);
  const std::vector<StoreRun> runs = reopened.Runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs[0].SameResult(Row("a", 0, 0.1)));
  EXPECT_TRUE(std::isnan(runs[0].metrics[1]));
  EXPECT_EQ(std::get<std::string>(runs[1].axis_values[1]), "difference");
  // Another sweep's store is refused, naming both.
  try {
    SweepStore other(file, Header("h2"));
    ADD_FAILURE();
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("hash h1"), HasSubstr("h2")));
  }
  // Not a store at all.
  const auto text = tu::WriteFile(dir / "not.sqlite", "hello, world\n");
  EXPECT_THROW(SweepStore{text}, StoreError);
  EXPECT_THROW(SweepStore(dir / "absent.sqlite", Header("h1"), true),
               StoreError);
}

// A store written before a metric existed (model_err, method §13) has no
// column for it: it is read with NULL there, and resumed (the writer adds the
// column; the runs already in it keep NULL, the new ones their value).
TEST(SweepStore, AStoreWithoutALaterMetricIsReadAndResumed) {
  const auto dir = tu::ScratchDir("store_old_schema");
  const auto file = dir / "old.sqlite";
  const std::vector<std::string> names = MetricNames();
  ASSERT_EQ(names.back(), "model_err");
  { SweepStore(file, Header("h1")).Insert(Row("a", 0, 0.1)); }
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "ALTER TABLE runs DROP COLUMN \"model_err\"",
                           nullptr, nullptr, nullptr),
              SQLITE_OK)
        << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  {
    const std::vector<StoreRun> runs = SweepStore(file).Runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_TRUE(std::isnan(runs[0].metrics.back()));
    EXPECT_EQ(runs[0].metrics[0], 0.1);
  }
  {
    SweepStore resumed(file, Header("h1"), true);
    EXPECT_TRUE(resumed.Insert(Row("b", 1, 0.2)));
  }
  const std::vector<StoreRun> runs = SweepStore(file).Runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(std::isnan(runs[0].metrics.back()));
  EXPECT_EQ(runs[1].metrics.back(), 0.2);
  EXPECT_TRUE(runs[1].SameResult(Row("b", 1, 0.2)));
}

TEST(SweepReport, AggregatesPerCellAndController) {
  const auto dir = tu::ScratchDir("report");
  SweepStore store(dir / "r.sqlite", Header("h"));
  // Cell 0: pd 1, 2, 3, 4 (four replicates); rfpt 0.5, 3, 1, diverged.
  const double pd[] = {1, 2, 3, 4}, rfpt[] = {0.5, 3, 1, 0};
  for (long r = 0; r < 4; ++r) {
    StoreRun a = Row("pd" + std::to_string(r), 2 * r, pd[r]);
    StoreRun b = Row("rf" + std::to_string(r), 2 * r + 1, rfpt[r]);
    a.cell = b.cell = 0;
    a.replicate = b.replicate = r;
    if (r == 3) {
      b.status = "diverged";
      b.diverged_at = 1.5;
    }
    store.Insert(a);
    store.Insert(b);
  }
  SweepReportOptions options;
  options.metrics = {"rms_e"};
  const SweepReport report = MakeSweepReport(store, options);
  EXPECT_EQ(report.runs_found, 8);
  // rfpt's three finished runs: median 1, mean 1.5; one of four diverged;
  // P(rfpt < pd) over the pairs (0.5 < 1, 3 > 2, 1 < 3, ∞ > 4) = 0.5.
  EXPECT_THAT(report.csv,
              HasSubstr("0,1e-06,difference,rfpt,rms_e,4,1,0.25,3,1,1.5,1.5,"));
  EXPECT_THAT(report.csv, HasSubstr(",0.5,"));
  EXPECT_THAT(report.json, HasSubstr("\"divergence_rate\": 0.25"));
  EXPECT_THAT(report.markdown, HasSubstr("1/4 |"));
  options.baseline = "slotine-li";
  EXPECT_THROW(MakeSweepReport(store, options), std::invalid_argument);
  options.baseline = "pd";
  options.metrics = {"rms_q"};
  EXPECT_THROW(MakeSweepReport(store, options), std::invalid_argument);
}

}  // namespace
}  // namespace rfpt
