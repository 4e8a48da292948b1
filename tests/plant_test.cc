// The plant: regressor of eq. 3, passive hook of eq. 1, and P0 (MuJoCo vs eq.
// 1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plant/mujoco_plant.h"
#include "plant/regressor.h"
#include "sim/plant_check.h"
#include "sim/plant_hooks.h"
#include "test_util.h"

namespace rfpt {
namespace {

// Eq. 1's left-hand side written out by hand, term by term.
Vec2 Eq1LeftHandSide(const VdpParams& p, const Vec2& q, const Vec2& qd,
                     const Vec2& qdd) {
  Vec2 f;
  for (int i = 0; i < 2; ++i) {
    const OscillatorParams& o = p.osc[i];
    f(i) = o.mass * qdd(i) + o.mu * (q(0) * q(0) + q(1) * q(1) - o.c) * qd(i) +
           o.k * q(i) + o.beta * std::pow(q(i), 3) +
           o.lambda * std::pow(q(i), 5);
  }
  return f;
}

TEST(Theta, LayoutMatchesSpec) {
  const Theta t = TrueTheta();
  const VdpParams p = VdpParams::FromTheta(t);
  EXPECT_DOUBLE_EQ(p.osc[0].mass, 10);
  EXPECT_DOUBLE_EQ(p.osc[1].mass, 15);
  EXPECT_DOUBLE_EQ(p.osc[1].mu, 2);
  EXPECT_DOUBLE_EQ(p.osc[1].c, 3);
  EXPECT_DOUBLE_EQ(p.osc[1].lambda, 3);
  EXPECT_EQ(p.theta(), t);
  EXPECT_NEAR((InitialModelTheta() - TrueTheta()).norm(), 18.581, 5e-4);
}

TEST(Regressor, ReproducesEq1OnRandomStates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  const VdpParams p = VdpParams::FromTheta(TrueTheta());
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 q(u(rng), u(rng)), qd(u(rng), u(rng)), qdd(u(rng), u(rng));
    const Vec2 via_regressor = VdpRegressor(q, qd, qdd) * TrueTheta();
    const Vec2 by_hand = Eq1LeftHandSide(p, q, qd, qdd);
    EXPECT_NEAR((via_regressor - by_hand).norm(), 0,
                1e-9 * (1 + by_hand.norm()));
  }
}

TEST(Regressor, RowsTouchOnlyTheirOwnBlock) {
  const Regressor y =
      VdpRegressor(Vec2(0.3, -0.7), Vec2(1.1, 0.2), Vec2(-2, 5));
  EXPECT_EQ((y.block<1, 6>(0, 6).norm()), 0);
  EXPECT_EQ((y.block<1, 6>(1, 0).norm()), 0);
  EXPECT_DOUBLE_EQ(y(0, 0), -2);
  EXPECT_DOUBLE_EQ(y(1, 6), 5);
}

TEST(PassiveHook, ForceEqualsEq1ForTrueParameters) {
  auto plant = PlantModel::Load(testing_util::ShippedModel());
  EXPECT_EQ(plant->params().theta(), TrueTheta());
  MjDataPtr d = plant->MakeData();
  PassivePlantHooks hooks(*plant);
  HookBinding bind(d.get(), &hooks);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const VdpParams p = VdpParams::FromTheta(TrueTheta());
  for (int trial = 0; trial < 50; ++trial) {
    const Vec2 q(u(rng), u(rng)), qd(u(rng), u(rng)),
        f(10 * u(rng), 10 * u(rng));
    SetJointState(*plant, d.get(), q, qd);
    SetControl(*plant, d.get(), f);
    mj_forward(plant->model(), d.get());
    const Vec2 expected_passive = -(Eq1LeftHandSide(p, q, qd, Vec2::Zero()));
    EXPECT_NEAR(d->qfrc_passive[0], expected_passive(0),
                1e-9 * (1 + std::abs(expected_passive(0))));
    EXPECT_NEAR(d->qfrc_passive[1], expected_passive(1),
                1e-9 * (1 + std::abs(expected_passive(1))));
    // And MuJoCo's acceleration is eq. 1 solved for q̈.
    const Vec2 qdd = JointAccelerations(*plant, d.get());
    EXPECT_NEAR((Eq1LeftHandSide(p, q, qd, qdd) - f).norm(), 0,
                1e-9 * (1 + f.norm()));
  }
}

TEST(PassiveHook, IgnoresDataItWasNotBoundTo) {
  auto plant = PlantModel::Load(testing_util::ShippedModel());
  MjDataPtr bound = plant->MakeData();
  MjDataPtr other = plant->MakeData();
  PassivePlantHooks hooks(*plant);
  HookBinding bind(bound.get(), &hooks);
  SetJointState(*plant, other.get(), Vec2(1, 1), Vec2(1, 1));
  mj_forward(plant->model(), other.get());
  EXPECT_EQ(other->qfrc_passive[0], 0);
  EXPECT_EQ(other->qfrc_passive[1], 0);
}

TEST(PlantCheck, MujocoAgreesWithIndependentEq1Integration) {
  auto plant = PlantModel::Load(testing_util::ShippedModel());
  const PlantCheckResult r = RunPlantCheck(*plant, 20.0);
  EXPECT_TRUE(r.finite);
  EXPECT_EQ(r.steps, 200000);
  EXPECT_LE(r.max_abs_dq, kPlantCheckTolerance);
}

TEST(PlantCheck, DetectsAWrongPlant) {
  // A model whose k1 differs from SPEC's table must fail P0: the check can
  // fail.
  const std::string xml = testing_util::ReplaceOnce(
      testing_util::ReadFile(testing_util::ShippedModel()),
      R"(name="osc1_stiffness_k" data="100")",
      R"(name="osc1_stiffness_k" data="100.01")");
  const auto path = testing_util::WriteFile(
      testing_util::ScratchDir("wrong_plant") / "coupled_vdp.xml", xml);
  auto plant = PlantModel::Load(path);
  EXPECT_GT(RunPlantCheck(*plant, 2.0).max_abs_dq, 1e-6);
}

}  // namespace
}  // namespace rfpt
