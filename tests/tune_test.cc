// The fair tuner's search (method §11) on objectives with a known optimum: it
// finds the optimum, spends exactly its budget, stays inside the bounds, is
// repeatable from its seed, and refuses bad problems by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

}  // namespace
}  // namespace rfpt
