// method §6's streaming metrics on synthetic signals with known values.
#include "sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "experiment/batch.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

TEST(CycleWindows, BoundariesAreExactInCycles) {
  const CycleRange w = CyclesIn(4.0, 8.0, 1e-4, 200000);
  EXPECT_EQ(w.begin, 40000);
  EXPECT_EQ(w.end, 80000);
  const CycleRange early = CyclesIn(0.0, 2.0, 1e-4, 200000);
  EXPECT_EQ(early.begin, 0);
  EXPECT_EQ(early.end, 20000);
  const CycleRange beyond = CyclesIn(4.0, 8.0, 1e-4, 20000);  // a 2 s run
  EXPECT_EQ(beyond.begin, beyond.end);
  const CycleRange odd =
      CyclesIn(0.3, 0.7, 0.1, 10);  // 0.3/0.1 rounds to 2.9999999999999996
  EXPECT_EQ(odd.begin, 3);
  EXPECT_EQ(odd.end, 7);
}

TEST(Metrics, KnownRmsMaxAndWindows) {
  // h = 0.01 s, 10 s = 1000 cycles. e = (a, 0) with a = 1 for t < 2, a = 3 for
  // 4 ≤ t < 8, a = −2 elsewhere; the deformation r − r_d = (0, d) with d = 4
  // early, 1 in the last 2 s.
  const double h = 0.01;
  const long n_total = 1000;
  MetricsAccumulator acc(MetricWindows{}, h, n_total);
  auto value = [](double t) {
    return t < 2 ? 1.0 : (t >= 4 && t < 8 ? 3.0 : -2.0);
  };
  for (long n = 0; n < n_total; ++n) {
    const double t = static_cast<double>(n) * h;
    CycleRecord rec(2);
    rec.e = AxisValues(value(t), 0);
    rec.r_desired = AxisValues(1, 1);
    rec.r = AxisValues(1, 1 + (t < 2 ? 4.0 : (t >= 8 ? 1.0 : 0.0)));
    rec.force = AxisValues(3, 4);
    acc.Add(n, rec.e, rec, AxisValues(3, 4), n < 100);
  }
  const std::vector<double> truth(12, 1.0);
  std::vector<double> end(12, 1.0);
  end[0] = 4;  // ‖Θ̂ − Θ‖ = 3
  const Metrics m = acc.Finish(end, truth);
  // 200 cycles of 1, 400 of 9, 400 of 4 → mean square (200 + 3600 + 1600)/1000
  // = 5.4.
  EXPECT_NEAR(m.rms_e, std::sqrt(5.4), 1e-12);
  EXPECT_EQ(m.max_e, 3.0);
  EXPECT_NEAR(m.rms_e_early, 1.0, 1e-12);
  EXPECT_NEAR(m.rms_e_window, 3.0, 1e-12);
  // the last 250 cycles, t ≥ 7.5: 50 of 3, 200 of −2
  EXPECT_NEAR(m.rms_e_late, std::sqrt((50 * 9.0 + 200 * 4.0) / 250), 1e-12);
  EXPECT_NEAR(m.rms_def_early, 4.0, 1e-12);
  EXPECT_NEAR(m.rms_def_late, 1.0, 1e-12);
  EXPECT_NEAR(m.rms_F, 5.0, 1e-12);
  EXPECT_NEAR(m.theta_err, 3.0, 1e-12);
  // Method §9's sums: |a| h over 200 cycles of 1, 200 + 200 of 2, 400 of 3.
  EXPECT_NEAR(m.iae, (200 * 1 + 400 * 2 + 400 * 3) * h, 1e-12);
  EXPECT_NEAR(m.ise, 5.4 * n_total * h, 1e-10);
  // Σ n h² |a| by segments [n1, n2) of constant |a|: |a| h² (n2(n2−1) −
  // n1(n1−1))/2.
  auto segment = [h](double a, double n1, double n2) {
    return a * h * h * (n2 * (n2 - 1) - n1 * (n1 - 1)) / 2;
  };
  EXPECT_NEAR(m.itae,
              segment(1, 0, 200) + segment(2, 200, 400) + segment(3, 400, 800) +
                  segment(2, 800, 1000),
              1e-10);
  EXPECT_NEAR(m.effort, 25.0 * n_total * h, 1e-10);
  EXPECT_EQ(m.tv_F, 0.0);  // a constant force
  EXPECT_NEAR(m.sat_fraction, 0.1, 1e-15);
}

TEST(Metrics, TotalVariationOfTheCommandedForce) {
  MetricsAccumulator acc(MetricWindows{}, 0.01, 100);
  for (long n = 0; n < 100; ++n) {
    CycleRecord rec(2);
    rec.force = AxisValues(n % 2 == 0 ? 3.0 : -3.0, 4.0);
    acc.Add(n, rec.e, rec, AxisVector::Zero(2), false);
  }
  const std::vector<double> zeros(12, 0.0);
  const Metrics m = acc.Finish(zeros, zeros);
  EXPECT_NEAR(m.tv_F, 99 * 6.0, 1e-12);
  EXPECT_EQ(m.effort, 0.0);  // what the engine got
  EXPECT_EQ(m.sat_fraction, 0.0);
}

TEST(Metrics, EmptyWindowIsNotANumber) {
  MetricsAccumulator acc(MetricWindows{}, 1e-4, 20000);
  const CycleRecord rec(2);
  acc.Add(0, rec.e, rec, rec.force, false);
  const std::vector<double> zeros(12, 0.0);
  const Metrics m = acc.Finish(zeros, zeros);
  EXPECT_TRUE(std::isnan(m.rms_e_window));
  EXPECT_EQ(m.rms_e, 0.0);
}

}  // namespace
}  // namespace rfpt

// Method §13's model_err on every plant: pd keeps Θ̂ = Θ̂_0, so with Θ̂_0 =
// 0.6 Θ_true every sample's force error is Y(−0.4 Θ_true) and model_err is
// 0.4 whatever the states; with Θ̂_0 = Θ_true it is 0. An adaptive run lands
// in between, finite.
namespace rfpt {
namespace {

class ModelErrorOnEveryPlant
    : public ::testing::TestWithParam<testing_util::PlantCase> {};

TEST_P(ModelErrorOnEveryPlant, IsTheRelativeForceErrorOfTheModel) {
  Scenario s = testing_util::ShippedScenario(GetParam().disturbed);
  s.duration = 1.0;
  const ParamVector truth = s.plant->theta_true();
  s.theta0 = 0.6 * truth;
  EXPECT_NEAR(Episode(s, MakeController(s, "pd")).Run().metrics.model_err, 0.4,
              1e-12);
  s.theta0 = truth;
  EXPECT_EQ(Episode(s, MakeController(s, "pd")).Run().metrics.model_err, 0.0);
  s.theta0 = 0.6 * truth;
  const double adaptive =
      Episode(s, MakeController(s, "slotine-li")).Run().metrics.model_err;
  EXPECT_TRUE(std::isfinite(adaptive));
  EXPECT_GT(adaptive, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Plants, ModelErrorOnEveryPlant,
                         ::testing::ValuesIn(testing_util::AllPlantCases()),
                         [](const auto& param_info) {
                           return param_info.param.plant;
                         });

// Samples are the cycles n ≡ 0 (mod kModelErrorEvery): a model that is wrong
// only between them is not seen.
TEST(ModelError, SamplesEveryKthCycle) {
  const Scenario s = testing_util::ShippedScenario("nominal");
  const PlantModel& plant = *s.plant;
  ControllerConfig right{plant.timestep(), s.GainsFor("pd"),
                         plant.theta_true()};
  ControllerConfig wrong = right;
  wrong.theta0 = 2.0 * plant.theta_true();
  const auto good = plant.MakeBuiltin("pd", right);
  const auto bad = plant.MakeBuiltin("pd", wrong);
  ModelErrorAccumulator acc(plant, AsSpan(plant.theta_true()));
  AxisVector q = AxisValues(0.3, -0.2), qd = AxisValues(1.0, 0.5),
             qdd = AxisValues(-2.0, 3.0);
  for (long n = 0; n < 3 * kModelErrorEvery; ++n) {
    acc.Add(n, q, qd, qdd, n % kModelErrorEvery == 0 ? *good : *bad);
  }
  EXPECT_EQ(acc.Value(), 0.0);
  ModelErrorAccumulator seen(plant, AsSpan(plant.theta_true()));
  seen.Add(0, q, qd, qdd, *bad);
  EXPECT_NEAR(seen.Value(), 1.0, 1e-15);
  EXPECT_TRUE(std::isnan(
      ModelErrorAccumulator(plant, AsSpan(plant.theta_true())).Value()));
}

}  // namespace
}  // namespace rfpt
