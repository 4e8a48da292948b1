// The named controllers on the MuJoCo plant.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "control/registry.h"
#include "control/slotine_li.h"
#include "plant/regressor.h"
#include "sim/closed_loop.h"
#include "test_util.h"

namespace rfpt {
namespace {

std::shared_ptr<const PlantModel> Plant() {
  static const auto plant = PlantModel::Load(testing_util::ShippedModel());
  return plant;
}

TEST(Registry, HasTheSevenControllersOfTheSpec) {
  std::vector<std::string> names;
  for (const ControllerInfo& c : AllControllers()) names.emplace_back(c.name);
  EXPECT_THAT(names,
              ::testing::ElementsAre("pd", "ct", "aidcr", "maidcr", "rfpt",
                                     "rfpt-maidcr", "slotine-li"));
  for (const ControllerInfo& c : AllControllers()) {
    EXPECT_EQ(MakeController(c.name, {})->name(), c.name);
    EXPECT_FALSE(c.description.empty());
  }
}

TEST(Registry, UnknownNameIsAnErrorListingTheKnownOnes) {
  try {
    MakeController("pid", {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown controller \"pid\""));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("rfpt-maidcr"));
  }
}

class EveryController : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryController, TracksOnThePlantAndResetRestartsIt) {
  const ClosedLoopRun a = RunClosedLoop(Plant(), GetParam(), 1.0, false);
  EXPECT_FALSE(a.result.diverged_at.has_value());
  EXPECT_EQ(a.result.cycles_run, 10000);
  EXPECT_LT(a.result.metrics.max_e, 0.25);
  const ClosedLoopRun b = RunClosedLoop(Plant(), GetParam(), 1.0, false);
  EXPECT_EQ(a.theta_end, b.theta_end);  // deterministic
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryController,
                         ::testing::Values("pd", "ct", "aidcr", "maidcr",
                                           "rfpt", "rfpt-maidcr", "slotine-li"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(ComputedTorque, WithTheExactModelRealisesTheDesiredAcceleration) {
  auto plant = Plant();
  Scenario s = BuiltinScenario(false, plant->path());
  s.duration = 1.0;
  s.theta0 = TrueTheta();
  const ControllerConfig config{1e-4, s.gains, s.theta0};
  Episode ep(plant, s, MakeController("ct", config));
  double worst = 0;
  while (ep.Step()) {
    worst = std::max(worst, (ep.last_realised_acceleration() -
                             ep.controller().last().r_desired)
                                .cwiseAbs()
                                .maxCoeff());
  }
  EXPECT_EQ(ep.cycle(), 10000);
  EXPECT_LE(worst, 1e-9);
}

TEST(SlotineLi, LyapunovFunctionDecreasesOnTheUndisturbedPlant) {
  // V = ½ sᵀ M s + ½ Θ̃ᵀ Γ⁻¹ Θ̃ with the true M = diag(m1, m2). SPEC §5's update
  // is one cycle delayed (Θ̂_{n+1} absorbs s_n), so s_n is paired with Θ̂_{n+1}:
  // pairing it with Θ̂_n instead shows an O(h) lag artefact (a rise of ~3e-6
  // relative over the first 30 cycles).
  auto plant = Plant();
  Scenario s = BuiltinScenario(false, plant->path());
  s.duration = 3.0;
  const ControllerConfig config{1e-4, s.gains, s.theta0};
  Episode ep(plant, s, MakeController("slotine-li", config));
  const auto& sl = dynamic_cast<const SlotineLiController&>(ep.controller());
  const Theta theta_true = TrueTheta();
  const Vec2 mass(theta_true(0), theta_true(6));
  Vec2 s_prev = Vec2::Zero();
  auto step_and_lyapunov = [&] {  // V(s_{n−1}, Θ̂_n) after cycle n
    ep.Step();
    const Theta err = sl.theta_hat() - theta_true;
    const double v = 0.5 * s_prev.dot(mass.cwiseProduct(s_prev)) +
                     0.5 * err.squaredNorm() / s.gains.sl_gamma;
    s_prev = sl.sliding();
    return v;
  };
  step_and_lyapunov();
  const double v0 = step_and_lyapunov();
  EXPECT_NEAR(v0, 0.5 * 18.581 * 18.581 / 300, 1e-3);
  double v_max = v0, v_end = v0;
  while (!ep.done()) {
    v_end = step_and_lyapunov();
    v_max = std::max(v_max, v_end);
  }
  EXPECT_EQ(ep.cycle(), 30000);
  EXPECT_LT(v_end, 0.9 * v0);
  EXPECT_LE(v_max, v0 * (1 + 1e-6));
}

TEST(RfptMaidcr, TracksAndLearnsOverTwentySeconds) {
  const ClosedLoopRun symbiosis =
      RunClosedLoop(Plant(), "rfpt-maidcr", 20.0, false);
  const ClosedLoopRun ct = RunClosedLoop(Plant(), "ct", 20.0, false);
  ASSERT_FALSE(symbiosis.result.diverged_at.has_value());
  EXPECT_LT(symbiosis.result.metrics.rms_e, 1e-3);
  const double initial_error = (InitialModelTheta() - TrueTheta()).norm();
  EXPECT_NEAR(initial_error, 18.581, 1e-3);
  EXPECT_LE((symbiosis.theta_end - TrueTheta()).norm(), 0.5 * initial_error);
  EXPECT_GE(ct.result.metrics.rms_e, 5 * symbiosis.result.metrics.rms_e);
}

}  // namespace
}  // namespace rfpt
