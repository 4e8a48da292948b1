// The two-link arm of method §8.2: its regressor against MuJoCo's own inverse
// dynamics and inertia matrix (the oracle is the engine, not a second copy of
// the formula), the Coriolis factoring Slotine–Li needs, Θ_true read from the
// model file, the model checks, and its P0.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "control/inertia.h"
#include "plants/planar_arm2/arm_model.h"
#include "plants/planar_arm2/arm_plant.h"
#include "plants/registry.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;
using Vec = ArmModel::Vec;
using Mat = ArmModel::Mat;

std::shared_ptr<const PlantModel> Arm() {
  return LoadPlant(tu::ShippedModel("planar_arm2.xml"));
}

struct State {
  Vec q, qd, qdd;
};
State RandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3),
      acc(-15, 15);
  State s;
  for (int i = 0; i < 2; ++i) {
    s.q(i) = angle(rng);
    s.qd(i) = rate(rng);
    s.qdd(i) = acc(rng);
  }
  return s;
}

// MuJoCo's inverse dynamics of `plant` at (q, q̇, q̈): the torque it needs.
Vec InverseDynamics(const PlantModel& plant, const State& s) {
  MjDataPtr d = plant.MakeData();
  for (int i = 0; i < 2; ++i) {
    d->qpos[plant.qpos_adr(i)] = s.q(i);
    d->qvel[plant.dof_adr(i)] = s.qd(i);
    d->qacc[plant.dof_adr(i)] = s.qdd(i);
  }
  mj_inverse(plant.model(), d.get());
  return {d->qfrc_inverse[plant.dof_adr(0)], d->qfrc_inverse[plant.dof_adr(1)]};
}

// MuJoCo's joint-space inertia matrix at q.
Mat EngineInertia(const PlantModel& plant, const Vec& q) {
  MjDataPtr d = plant.MakeData();
  for (int i = 0; i < 2; ++i) d->qpos[plant.qpos_adr(i)] = q(i);
  mj_forward(plant.model(), d.get());
  mjtNum full[4];
  mj_fullM(plant.model(), full, d->qM);
  Mat m;
  m << full[0], full[1], full[2], full[3];
  return m;
}

TEST(Arm, RegressorEqualsMujocoInverseDynamics) {
  const auto plant = Arm();
  const ArmModel::Theta theta = plant->theta_true();
  std::mt19937 rng(3);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    const State s = RandomState(rng);
    const Vec tau = InverseDynamics(*plant, s);
    const Vec ours = ArmModel::Y(s.q, s.qd, s.qd, s.qdd) * theta;
    worst = std::max(
        worst, (ours - tau).cwiseAbs().maxCoeff() / tau.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-9);
}

// The gravity torque alone (q̇ = q̈ = 0): its sign convention is the model's.
TEST(Arm, GravityTorqueHasTheModelsSign) {
  const auto plant = Arm();
  // Both links along +x: holding them takes a positive (lifting) torque of
  // a4 + a5 at the shoulder and a5 at the elbow.
  const Vec tau =
      InverseDynamics(*plant, {Vec::Zero(), Vec::Zero(), Vec::Zero()});
  const ParamVector& th = plant->theta_true();
  EXPECT_NEAR(tau(0), th(kArmA4) + th(kArmA5), 1e-9);
  EXPECT_NEAR(tau(1), th(kArmA5), 1e-9);
  EXPECT_GT(tau(0), 0);
  // Hanging straight down, gravity needs no torque.
  const Vec hanging =
      InverseDynamics(*plant, {Vec(-M_PI / 2, 0), Vec::Zero(), Vec::Zero()});
  EXPECT_NEAR(hanging.norm(), 0, 1e-9);
}

TEST(Arm, InertiaFromYIsMujocosAndPositiveDefinite) {
  const auto plant = Arm();
  const ArmModel::Theta theta = plant->theta_true();
  std::mt19937 rng(5);
  for (int n = 0; n < 200; ++n) {
    const Vec q = RandomState(rng).q;
    const Mat from_y = InertiaByDifferences<ArmModel>(q, theta);
    EXPECT_LE((from_y - from_y.transpose()).norm(), 1e-12);
    EXPECT_LE((ArmModel::Inertia(q, theta) - from_y).norm(), 1e-12);
    EXPECT_LE((from_y - EngineInertia(*plant, q)).norm(), 1e-9);
    const Eigen::SelfAdjointEigenSolver<Mat> eig(from_y);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.1) << q.transpose();
  }
}

// C(q, q̇) v = Y(q, q̇, v, 0) Θ − G − B v is the factoring whose Ṁ − 2C is
// skew-symmetric (xᵀ(Ṁ − 2C)x = 0), which Slotine–Li's proof needs.
TEST(Arm, CoriolisFactoringIsSkewSymmetric) {
  const ArmModel::Theta theta = Arm()->theta_true();
  std::mt19937 rng(9);
  for (int n = 0; n < 200; ++n) {
    const State s = RandomState(rng);
    const Vec zero = Vec::Zero();
    const ArmModel::Regressor y0 = ArmModel::Y(s.q, s.qd, zero, zero);
    Mat c;
    for (int j = 0; j < 2; ++j) {
      const Vec v = Vec::Unit(j);
      c.col(j) = (ArmModel::Y(s.q, s.qd, v, zero) - y0) * theta;
      c(j, j) -= theta(j == 0 ? kArmA6 : kArmA7);  // the damping B v
    }
    const double dt = 1e-6;
    const Mat m_dot = (ArmModel::Inertia(s.q + dt * s.qd, theta) -
                       ArmModel::Inertia(s.q - dt * s.qd, theta)) /
                      (2 * dt);
    const Vec x = s.qdd;  // any vector
    EXPECT_NEAR(x.dot((m_dot - 2 * c) * x), 0, 1e-6 * (1 + x.squaredNorm()));
  }
}

TEST(Arm, ThetaTrueIsComputedFromTheModelFile) {
  const auto plant = Arm();
  const ParamVector& th = plant->theta_true();
  // Method §8.2's arm: m2 l1 lc2 = 5 · 1.0 · 0.4, g m2 lc2 = 9.81 · 5 · 0.4,
  // g (m1 lc1 + m2 l1) = 9.81 (8 · 0.5 + 5 · 1.0), the joints' damping.
  EXPECT_NEAR(th(kArmA2), 2.0, 1e-12);
  EXPECT_NEAR(th(kArmA4), 9.81 * 9.0, 1e-12);
  EXPECT_NEAR(th(kArmA5), 9.81 * 2.0, 1e-12);
  EXPECT_EQ(th(kArmA6), 0.5);
  EXPECT_EQ(th(kArmA7), 0.3);
  EXPECT_EQ(plant->theta_initial(), 0.6 * th);
  // Another mass in the file gives another Θ_true: nothing is typed in.
  const std::string heavier =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel("planar_arm2.xml")),
                      R"(size="0.04"
              mass="5")",
                      R"(size="0.04"
              mass="6")");
  const auto path =
      tu::WriteFile(tu::ScratchDir("arm_heavier") / "planar_arm2.xml", heavier);
  const auto other = LoadPlant(path);
  EXPECT_NEAR(other->theta_true()(kArmA2), 6 * 0.4, 1e-12);
  EXPECT_NEAR(other->theta_true()(kArmA5), 9.81 * 6 * 0.4, 1e-12);
  EXPECT_TRUE(AllPass(other->SelfCheck(1.0)));
}

// A model with a term Θ does not hold is refused, naming the problem.
TEST(Arm, ModelsWithUnmodelledTermsAreRefused) {
  const std::string xml = tu::ReadFile(tu::ShippedModel("planar_arm2.xml"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"(axis="0 -1 0" damping="0.5")", R"(axis="0 1 0" damping="0.5")"},
      {R"(damping="0.5" armature="0")", R"(damping="0.5" armature="0.1")"},
      {R"(damping="0.3" armature="0"
               limited="false")",
       R"(damping="0.3" armature="0" frictionloss="1"
               limited="false")"},
      {R"(gravity="0 0 -9.81")", R"(gravity="1 0 -9.81")"},
      {R"(<body name="link2" pos="1.0 0 0">)",
       R"(<body name="link2" pos="1.0 0 0.1">)"},
  };
  const std::vector<std::string> problems = {
      "hinge axis must be 0 -1 0", "armature must be 0",
      "frictionloss must be 0", "gravity must act along z",
      "on the first link's +x axis"};
  for (size_t k = 0; k < cases.size(); ++k) {
    const auto path = tu::WriteFile(
        tu::ScratchDir("arm_refused_" + std::to_string(k)) / "planar_arm2.xml",
        tu::ReplaceOnce(xml, cases[k].first, cases[k].second));
    try {
      LoadPlant(path);
      ADD_FAILURE() << "accepted: " << cases[k].second;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(problems[k]), std::string::npos)
          << e.what();
    }
  }
}

TEST(Arm, PlantCheckPasses) {
  const std::vector<PlantCheckResult> parts = Arm()->SelfCheck(20.0);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].steps, kArmInverseDynamicsStates);
  EXPECT_LE(parts[0].max_error, 1e-9);
  EXPECT_GT(parts[0].max_error, 0);  // the formula and the engine, not a copy
  EXPECT_EQ(parts[1].steps, 200000);
  EXPECT_LE(parts[1].max_error, 1e-4);
  EXPECT_GT(parts[1].max_error, 0);
  EXPECT_TRUE(AllPass(parts));
}

}  // namespace
}  // namespace rfpt
