// The plants: regressors of eq. 3 (and §8.1), passive hooks of eq. 1, M̂ from
// Y, and each plant's P0 (MuJoCo vs an independent integration).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "control/inertia.h"
#include "plant/plant_hooks.h"
#include "plants/registry.h"
#include "plants/vdp/vdp_model.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;

// One oscillator of eq. 1, written out by hand in method §1's columns.
struct Osc {
  double m, mu, c, k, beta, lambda;
};
const std::vector<Osc> kPairTruth = {{10, 1, 3, 100, 1, 2},
                                     {15, 2, 3, 120, 2, 3}};
const std::vector<Osc> kChainTruth = {
    {10, 1, 3, 100, 1, 2}, {15, 2, 3, 120, 2, 3}, {12, 1.5, 3, 90, 1.5, 2.5}};

// Eq. 1's left-hand side, term by term.
std::vector<double> Eq1LeftHandSide(const std::vector<Osc>& p,
                                    const std::vector<double>& q,
                                    const std::vector<double>& qd,
                                    const std::vector<double>& qdd) {
  double r2 = 0;
  for (double x : q) r2 += x * x;
  std::vector<double> f(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    f[i] = p[i].m * qdd[i] + p[i].mu * (r2 - p[i].c) * qd[i] + p[i].k * q[i] +
           p[i].beta * std::pow(q[i], 3) + p[i].lambda * std::pow(q[i], 5);
  }
  return f;
}

template <int N>
void ExpectRegressorReproducesEq1(const std::vector<Osc>& truth,
                                  const ParamVector& theta_true) {
  using Model = VdpModel<N>;
  using Vec = typename Model::Vec;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  const typename Model::Theta theta = theta_true;
  for (int trial = 0; trial < 200; ++trial) {
    Vec q, qd, qdd;
    for (int i = 0; i < N; ++i) {
      q(i) = u(rng);
      qd(i) = u(rng);
      qdd(i) = u(rng);
    }
    const Vec via_y = Model::Y(q, qd, qd, qdd) * theta;
    const std::vector<double> by_hand = Eq1LeftHandSide(
        truth, {q.data(), q.data() + N}, {qd.data(), qd.data() + N},
        {qdd.data(), qdd.data() + N});
    for (int i = 0; i < N; ++i) {
      EXPECT_NEAR(via_y(i), by_hand[i], 1e-9 * (1 + std::abs(by_hand[i])));
    }
  }
}

TEST(Plants, TrueParametersComeFromTheModelFile) {
  const auto pair = LoadPlant(tu::ShippedModel());
  Eigen::Matrix<double, 12, 1> expected;
  expected << 10, 1, 3, 100, 1, 2, 15, 2, 6, 120, 2, 3;
  EXPECT_EQ(Eigen::VectorXd(pair->theta_true()), Eigen::VectorXd(expected));
  EXPECT_NEAR((pair->theta_initial() - pair->theta_true()).norm(), 18.581,
              5e-4);
  const auto chain = LoadPlant(tu::ShippedModel("vdp_chain3.xml"));
  EXPECT_NEAR((chain->theta_initial() - chain->theta_true()).norm(), 22.097,
              5e-4);
  EXPECT_EQ(chain->theta_true()(12), 12);
  EXPECT_EQ(chain->parameters()[17].symbol, "lambda3");
  EXPECT_EQ(chain->parameters()[17].unit, "N/m⁵");
}

TEST(Regressor, ReproducesEq1OnRandomStates) {
  ExpectRegressorReproducesEq1<2>(kPairTruth,
                                  LoadPlant(tu::ShippedModel())->theta_true());
  ExpectRegressorReproducesEq1<3>(
      kChainTruth, LoadPlant(tu::ShippedModel("vdp_chain3.xml"))->theta_true());
}

TEST(Regressor, RowsTouchOnlyTheirOwnBlock) {
  const auto y = VdpModel<3>::Y(Eigen::Vector3d(0.3, -0.7, 0.2),
                                Eigen::Vector3d(9, 9, 9),  // unused: v counts
                                Eigen::Vector3d(1.1, 0.2, -0.4),
                                Eigen::Vector3d(-2, 5, 7));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) {
        EXPECT_EQ((y.block<1, 6>(i, 6 * j).norm()), 0);
      }
    }
  }
  EXPECT_EQ(y(0, 0), -2);
  EXPECT_EQ(y(1, 6), 5);
  EXPECT_EQ(y(2, 12), 7);
  EXPECT_DOUBLE_EQ(y(0, 1), 1.1 * (0.09 + 0.49 + 0.04));  // v1 Σ q²
}

TEST(Inertia, FromTheRegressorIsTheMassDiagonalExactly) {
  Eigen::Matrix<double, 18, 1> theta;
  theta.setConstant(0.7);
  theta(0) = 10;
  theta(6) = -3;  // a collapsed estimate: clamped
  theta(12) = 12.5;
  const Eigen::Matrix3d m =
      InertiaByDifferences<VdpModel<3>>(Eigen::Vector3d(0.4, -1.2, 2), theta);
  EXPECT_EQ(m, Eigen::Vector3d(10, -3, 12.5).asDiagonal().toDenseMatrix());
  const ClampedInertia<3> clamped(m);
  EXPECT_EQ(clamped.matrix().diagonal(), Eigen::Vector3d(10, 1e-6, 12.5));
  EXPECT_EQ(clamped.Apply(Eigen::Vector3d(1, 2, 3)),
            Eigen::Vector3d(10, 2e-6, 37.5));
  EXPECT_EQ(clamped.Solve(Eigen::Vector3d(10, 2e-6, 25)),
            Eigen::Vector3d(1, 2, 2));
}

template <int N>
void ExpectClosedFormInertiaEqualsTheRegressorDifferences() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 100; ++trial) {
    typename VdpModel<N>::Vec q;
    typename VdpModel<N>::Theta theta;
    for (int i = 0; i < N; ++i) q(i) = u(rng);
    for (int i = 0; i < VdpModel<N>::kParams; ++i) theta(i) = 10 * u(rng);
    EXPECT_EQ(VdpModel<N>::Inertia(q, theta),
              (InertiaByDifferences<VdpModel<N>>(q, theta)));
  }
}

TEST(Inertia, ClosedFormEqualsTheRegressorDifferences) {
  ExpectClosedFormInertiaEqualsTheRegressorDifferences<2>();
  ExpectClosedFormInertiaEqualsTheRegressorDifferences<3>();
}

TEST(Inertia, AGeneralMatrixIsSymmetrisedAndItsEigenvaluesClamped) {
  Eigen::Matrix2d m;
  m << 2, 1.2, 0.8, -1;  // symmetric part [[2, 1], [1, -1]]: one negative λ
  const ClampedInertia<2> clamped(m);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(clamped.matrix());
  EXPECT_NEAR(eig.eigenvalues()(0), 1e-6, 1e-12);
  EXPECT_GT(eig.eigenvalues()(1), 2);
  EXPECT_LE((clamped.matrix() - clamped.matrix().transpose()).norm(), 1e-15);
  const Eigen::Vector2d v(0.3, -0.2);
  EXPECT_NEAR((clamped.Solve(clamped.Apply(v)) - v).norm(), 0, 1e-6);
  // A symmetric positive definite matrix is kept as it is.
  Eigen::Matrix2d spd;
  spd << 3, 1, 1, 2;
  EXPECT_EQ(ClampedInertia<2>(spd).matrix(), spd);
  // Positive but below the clamp: raised to it.
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  const Eigen::Matrix2d tiny =
      r * Eigen::Vector2d(5e-7, 3).asDiagonal() * r.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> raised(
      ClampedInertia<2>(tiny).matrix());
  EXPECT_NEAR(raised.eigenvalues()(0), 1e-6, 1e-12);
  EXPECT_NEAR(raised.eigenvalues()(1), 3, 1e-12);
}

class EveryVdpPlant : public ::testing::TestWithParam<tu::PlantCase> {};

TEST_P(EveryVdpPlant, PassiveHookAndMujocoSolveEq1) {
  const auto plant = LoadPlant(tu::ShippedModel(GetParam().model));
  const std::vector<Osc>& truth = plant->dof() == 2 ? kPairTruth : kChainTruth;
  const int n = plant->dof();
  MjDataPtr d = plant->MakeData();
  PassiveOnlyHooks hooks(*plant);
  HookBinding bind(d.get(), &hooks);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    AxisVector q(n), qd(n), f(n);
    for (int i = 0; i < n; ++i) {
      q(i) = u(rng);
      qd(i) = u(rng);
      f(i) = 10 * u(rng);
    }
    plant->SetState(d.get(), q, qd);
    plant->SetControl(d.get(), f);
    mj_forward(plant->model(), d.get());
    const std::vector<double> qv(q.data(), q.data() + n),
        qdv(qd.data(), qd.data() + n);
    const std::vector<double> passive =
        Eq1LeftHandSide(truth, qv, qdv, std::vector<double>(n, 0.0));
    const AxisVector qdd = plant->Accelerations(d.get());
    const std::vector<double> lhs = Eq1LeftHandSide(
        truth, qv, qdv, std::vector<double>(qdd.data(), qdd.data() + n));
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(d->qfrc_passive[plant->dof_adr(i)], -passive[i],
                  1e-9 * (1 + std::abs(passive[i])));
      EXPECT_NEAR(lhs[i], f(i), 1e-9 * (1 + std::abs(f(i))));
    }
  }
}

TEST_P(EveryVdpPlant, PassiveHookIgnoresDataItWasNotBoundTo) {
  const auto plant = LoadPlant(tu::ShippedModel(GetParam().model));
  MjDataPtr bound = plant->MakeData();
  MjDataPtr other = plant->MakeData();
  PassiveOnlyHooks hooks(*plant);
  HookBinding bind(bound.get(), &hooks);
  plant->SetState(other.get(), AxisVector::Ones(plant->dof()),
                  AxisVector::Ones(plant->dof()));
  mj_forward(plant->model(), other.get());
  for (int i = 0; i < plant->model()->nv; ++i) {
    EXPECT_EQ(other->qfrc_passive[i], 0);
  }
}

TEST_P(EveryVdpPlant, MujocoAgreesWithItsIndependentOracle) {
  const auto plant = LoadPlant(tu::ShippedModel(GetParam().model));
  const PlantCheckResult r = plant->SelfCheck(20.0).at(0);
  EXPECT_TRUE(r.finite);
  EXPECT_EQ(r.steps, 200000);
  EXPECT_LE(r.max_error, 1e-9);
  EXPECT_GT(r.max_error, 0);  // two different integrations, not one copied
  EXPECT_TRUE(r.pass());
}

TEST_P(EveryVdpPlant, TheCheckDetectsAWrongPlant) {
  // A model whose k1 differs from the method's table must fail P0.
  const std::string xml =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel(GetParam().model)),
                      R"(name="osc1_stiffness_k" data="100")",
                      R"(name="osc1_stiffness_k" data="100.01")");
  const auto path = tu::WriteFile(
      tu::ScratchDir("wrong_" + GetParam().plant) / GetParam().model, xml);
  const PlantCheckResult r = LoadPlant(path)->SelfCheck(2.0).at(0);
  EXPECT_GT(r.max_error, 1e-6);
  EXPECT_FALSE(r.pass());
}

INSTANTIATE_TEST_SUITE_P(Plants, EveryVdpPlant,
                         ::testing::ValuesIn(tu::VdpPlantCases()),
                         [](const auto& param_info) {
                           return param_info.param.plant;
                         });

}  // namespace
}  // namespace rfpt
