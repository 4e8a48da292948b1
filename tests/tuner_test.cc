// The parameter tuners: Gram–Schmidt (modified AIDCR) and Lyapunov (original
// AIDCR).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "control/gram_schmidt_tuner.h"
#include "control/lyapunov_tuner.h"

namespace rfpt {
namespace {

using Mat37 = Eigen::Matrix<double, 3, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec3 = Eigen::Matrix<double, 3, 1>;

Mat37 RandomRows(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Mat37 y;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 7; ++j) y(i, j) = n(rng);
  return y;
}

Vec7 RandomVec7(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Vec7 v;
  for (int j = 0; j < 7; ++j) v(j) = n(rng);
  return v;
}

TEST(GramSchmidt, OrthogonalisedRowsAreOrthogonal) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat37 y = RandomRows(rng);
    Vec7 theta = Vec7::Zero();
    Mat37 yt;
    GramSchmidtUpdate<3, 7, Eigen::ColMajor>(y, Vec3::Ones(), 1.0, 0.0, theta,
                                             &yt);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j)
        EXPECT_NEAR(yt.row(i).dot(yt.row(j)), 0,
                    1e-12 * yt.row(i).norm() * yt.row(j).norm());
  }
}

TEST(GramSchmidt, RemovesExactlyTheRowSpaceComponentInOneStep) {
  // With b = Y Θ̃, hα = 1 and ε = 0 the step adds the projection of Θ̃ on
  // span(rows of Y).
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat37 y = RandomRows(rng);
    const Vec7 theta_true = RandomVec7(rng);
    Vec7 theta_hat = RandomVec7(rng);
    const Vec7 error = theta_true - theta_hat;
    const Vec7 projection =
        y.transpose() * (y * y.transpose()).ldlt().solve(y * error);
    GramSchmidtUpdate<3, 7, Eigen::ColMajor>(y, y * error, 1.0, 0.0, theta_hat);
    const Vec7 error_after = theta_true - theta_hat;
    EXPECT_NEAR((error_after - (error - projection)).norm(), 0,
                1e-10 * error.norm());
    EXPECT_NEAR((y * error_after).norm(), 0, 1e-10 * error.norm() * y.norm());
  }
}

TEST(GramSchmidt, NeverIncreasesTheParameterError) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> step(1e-4, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Mat37 y = RandomRows(rng);
    const Vec7 theta_true = RandomVec7(rng);
    Vec7 theta_hat = RandomVec7(rng);
    const double before = (theta_true - theta_hat).norm();
    GramSchmidtUpdate<3, 7, Eigen::ColMajor>(y, y * (theta_true - theta_hat),
                                             step(rng), 1e-6, theta_hat);
    EXPECT_LE((theta_true - theta_hat).norm(), before * (1 + 1e-12));
  }
}

TEST(GramSchmidt, AlreadyOrthogonalRowsAreLeftAsTheyAre) {
  // The van der Pol regressor's rows touch disjoint columns, so they are
  // orthogonal already.
  Eigen::Matrix<double, 2, 4> y;
  y << 1, 2, 0, 0, 0, 0, 3, -1;
  Eigen::Matrix<double, 4, 1> theta = Eigen::Matrix<double, 4, 1>::Zero();
  Eigen::Matrix<double, 2, 4> yt;
  GramSchmidtUpdate<2, 4, Eigen::ColMajor>(y, Eigen::Vector2d(1, 1), 1.0, 0.0,
                                           theta, &yt);
  EXPECT_EQ(yt, y);
}

TEST(Lyapunov, PSolvesTheLyapunovEquation) {
  for (const double lambda : {1.0, 10.0, 37.0}) {
    const double K1 = lambda * lambda, K2 = 2 * lambda;
    Eigen::Matrix2d a;
    a << 0, 1, -K1, -K2;
    const Eigen::Matrix2d p = LyapunovP(K1, K2);
    const Eigen::Matrix2d residual =
        a.transpose() * p + p * a + Eigen::Matrix2d::Identity();
    EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-12) << "lambda = " << lambda;
    EXPECT_GT(p.determinant(), 0);  // positive definite
    EXPECT_GT(p(0, 0), 0);
  }
}

TEST(Lyapunov, UpdateIsHGammaPhiTransposeS) {
  Eigen::Matrix<double, 2, 3> y;
  y << 1, 2, 3, 4, 5, 6;
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  const Eigen::Vector2d m_hat(2, 4), e(0.1, 0.2), ed(-0.3, 0.5);
  const Eigen::Vector2d s = LyapunovSliding<2>(e, ed, 0.5, 0.25);
  EXPECT_EQ(s, Eigen::Vector2d(0.5 * e + 0.25 * ed));
  // M̂⁻¹ s for M̂ = diag(m̂), as the controllers pass it.
  LyapunovUpdate<2, 3, Eigen::ColMajor>(y, s.cwiseQuotient(m_hat), 10.0, theta);
  const Eigen::Vector3d expected =
      10.0 * (m_hat.cwiseInverse().asDiagonal() * y).transpose() * s;
  EXPECT_NEAR((theta - expected).norm(), 0, 1e-14);
}

}  // namespace
}  // namespace rfpt
