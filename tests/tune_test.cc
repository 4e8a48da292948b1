// The fair tuner's search (method §11) on objectives with a known optimum: it
// finds the optimum, spends exactly its budget, stays inside the bounds, is
// repeatable from its seed, and refuses bad problems by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/report.h"
#include "tune/objective.h"
#include "tune/tuner.h"

namespace rfpt {
namespace {

using ::testing::HasSubstr;

// Two gains shaped like a controller's: Λ ∈ [1, 100] and Kc ∈ [−1e8, −1e3],
// both on a log scale, starting at the method's defaults.
std::vector<TuneDimension> TwoGains() {
  return {{"lambda", 1, 100, true, 10}, {"rfpt_Kc", -1e8, -1e3, true, -1e6}};
}

// A bowl in log coordinates with its minimum at Λ = 23, Kc = −3e4.
double Bowl(const std::vector<double>& g) {
  const double a = std::log10(g[0] / 23.0);
  const double b = std::log10(g[1] / -3e4);
  return a * a + 2 * b * b;
}

TEST(Tune, FindsTheKnownOptimum) {
  const auto dims = TwoGains();
  const TuneResult r = Tune(dims, {200, 7}, Bowl);
  const TuneEvaluation& best = r.evaluations[r.best];
  EXPECT_NEAR(std::log10(best.gains[0]), std::log10(23.0), 0.03);
  EXPECT_NEAR(std::log10(-best.gains[1]), std::log10(3e4), 0.03);
  EXPECT_LT(best.objective, 2e-3);
  // The record: best-so-far never rises and ends at the best.
  for (size_t k = 1; k < r.best_so_far.size(); ++k)
    EXPECT_LE(r.best_so_far[k], r.best_so_far[k - 1]);
  EXPECT_EQ(r.best_so_far.back(), best.objective);
}

TEST(Tune, SpendsExactlyItsBudget) {
  for (const int budget : {1, 5, 60, 150}) {
    int calls = 0;
    auto count = [&calls](const std::vector<double>& g) {
      ++calls;
      return Bowl(g);
    };
    const TuneResult r = Tune(TwoGains(), {budget, 1}, count);
    EXPECT_EQ(calls, budget);
    EXPECT_EQ(static_cast<int>(r.evaluations.size()), budget);
  }
  // A flat objective, on which the search has nothing to follow, still gets
  // all of it.
  int calls = 0;
  Tune(TwoGains(), {80, 3}, [&calls](const std::vector<double>&) {
    ++calls;
    return 1.0;
  });
  EXPECT_EQ(calls, 80);
}

TEST(Tune, StaysInsideTheBounds) {
  std::vector<TuneDimension> dims = TwoGains();
  dims.push_back({"linear", -2, 3, false, 0});
  // The optimum outside the box pushes the search to its edges.
  const TuneResult r = Tune(dims, {120, 5}, [](const std::vector<double>& g) {
    return -std::log(g[0]) + std::log(-g[1]) - g[2];
  });
  for (const TuneEvaluation& e : r.evaluations) {
    for (size_t i = 0; i < dims.size(); ++i) {
      EXPECT_GE(e.gains[i], dims[i].lo) << dims[i].name;
      EXPECT_LE(e.gains[i], dims[i].hi) << dims[i].name;
    }
  }
  const TuneEvaluation& best = r.evaluations[r.best];
  EXPECT_GT(best.gains[0], 80);
  EXPECT_GT(best.gains[1], -2e3);
  EXPECT_GT(best.gains[2], 2.5);
  // The first point is the start (the defaults).
  EXPECT_NEAR(r.evaluations[0].gains[0], 10, 1e-9);
  EXPECT_NEAR(r.evaluations[0].gains[1], -1e6, 1e-3);
}

TEST(Tune, TheSeedFixesTheSearch) {
  const TuneResult a = Tune(TwoGains(), {40, 11}, Bowl);
  const TuneResult b = Tune(TwoGains(), {40, 11}, Bowl);
  const TuneResult c = Tune(TwoGains(), {40, 12}, Bowl);
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  bool differs = false;
  for (size_t k = 0; k < a.evaluations.size(); ++k) {
    EXPECT_EQ(a.evaluations[k].gains, b.evaluations[k].gains);
    differs |= a.evaluations[k].gains != c.evaluations[k].gains;
  }
  EXPECT_TRUE(differs) << "another seed, another search";
}

TEST(Tune, NonFiniteObjectiveCountsAsWorstAndAFailureStopsTheSearch) {
  const TuneResult r =
      Tune(TwoGains(), {30, 2}, [](const std::vector<double>& g) {
        return g[0] > 50 ? std::nan("") : Bowl(g);
      });
  for (const TuneEvaluation& e : r.evaluations) {
    if (e.gains[0] > 50) {
      EXPECT_TRUE(std::isinf(e.objective));
    }
  }
  int calls = 0;
  EXPECT_THROW(Tune(TwoGains(), {30, 2},
                    [&calls](const std::vector<double>&) -> double {
                      if (++calls == 4) throw std::runtime_error("run failed");
                      return 1.0;
                    }),
               std::runtime_error);
  EXPECT_EQ(calls, 4);
}

TEST(Tune, BadProblemsAreRefusedByName) {
  auto problem = [](std::vector<TuneDimension> dims, int budget) {
    try {
      CheckTuneProblem(dims, {budget, 0});
      return std::string("accepted");
    } catch (const TuneError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_THAT(problem(TwoGains(), 0), HasSubstr("budget must be at least 1"));
  EXPECT_THAT(problem({}, 10), HasSubstr("no gain to tune"));
  EXPECT_THAT(problem({{"lambda", 100, 1, true, 10}}, 10),
              HasSubstr("gain lambda: the interval"));
  EXPECT_THAT(problem({{"lambda", std::nan(""), 1, false, 0}}, 10),
              HasSubstr("must be finite"));
  EXPECT_THAT(problem({{"k", -1, 1, true, 0.5}}, 10),
              HasSubstr("gain k: a log-scale interval must not contain 0"));
  EXPECT_THAT(problem({{"lambda", 1, 100, true, 200}}, 10),
              HasSubstr("gain lambda: the start 200"));
  EXPECT_EQ(problem(TwoGains(), 1), "accepted");
}

// A finished run with these three metrics (the others zero), or a diverged one.
RunOutcome Finished(double rms_e, double ise, double effort) {
  const std::vector<std::string> names = MetricNames();
  RunOutcome o;
  o.metrics.assign(names.size(), 0.0);
  auto set = [&](const char* name, double v) {
    o.metrics[static_cast<size_t>(std::find(names.begin(), names.end(), name) -
                                  names.begin())] = v;
  };
  set("rms_e", rms_e);
  set("ise", ise);
  set("effort", effort);
  return o;
}
RunOutcome Diverged() { return {true, {}}; }

// Method §10.2, by its formulas: lqr = ise/T + ρ·effort/T; a diverged run
// 1e3 × the default gains' objective on its replicate; rms_e as §11 says.
TEST(Objective, FormulasAndTheDivergencePenalty) {
  const double T = 2.0, rho = 1e-4;
  const Objective lqr = Objective::Named("lqr", rho);
  const std::vector<RunOutcome> defaults = {
      Finished(0.1, 0.02, 300), Finished(0.2, 0.04, 500), Diverged()};
  const std::vector<RunOutcome> runs = {Diverged(), Finished(0.3, 0.5, 100),
                                        Diverged()};
  const std::vector<double> v = ObjectiveValues(lqr, runs, defaults, T, "x");
  ASSERT_EQ(v.size(), 3u);
  const double d0 = 0.02 / T + rho * 300 / T, d1 = 0.04 / T + rho * 500 / T;
  EXPECT_DOUBLE_EQ(v[0], 1e3 * d0);
  EXPECT_DOUBLE_EQ(v[1], 0.5 / T + rho * 100 / T);
  // Its default diverged too: the mean of the finished defaults.
  EXPECT_DOUBLE_EQ(v[2], 1e3 * (d0 + d1) / 2);
  // rms_e: §11's 1 m for a diverged run, whatever the defaults did.
  const std::vector<double> e =
      ObjectiveValues(Objective::Named("rms_e", 0), runs, {}, T, "x");
  EXPECT_EQ(e, (std::vector<double>{1.0, 0.3, 1.0}));
  // Every default diverged: the penalty is undefined, said by name.
  const std::vector<RunOutcome> all_diverged = {Diverged(), Diverged(),
                                                Diverged()};
  try {
    ObjectiveValues(lqr, runs, all_diverged, T, "pd on delay");
    ADD_FAILURE() << "no error";
  } catch (const ObjectiveError& err) {
    EXPECT_THAT(err.what(),
                HasSubstr("pd on delay: the default gains diverge"));
  }
  EXPECT_THROW(Objective::Named("lqr", -1), ObjectiveError);
  EXPECT_THROW(Objective::Named("lqr", std::nan("")), ObjectiveError);
  EXPECT_THROW(Objective::Named("mse", 0), ObjectiveError);
}

}  // namespace
}  // namespace rfpt
