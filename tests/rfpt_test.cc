// The RFPT deformation of eq. 6.
#include "control/rfpt.h"

#include <gtest/gtest.h>

namespace rfpt {
namespace {

TEST(RfptSigmoid, IsXOverOnePlusAbsX) {
  EXPECT_DOUBLE_EQ(RfptSigmoid(0), 0);
  EXPECT_DOUBLE_EQ(RfptSigmoid(1), 0.5);
  EXPECT_DOUBLE_EQ(RfptSigmoid(-3), -0.75);
}

TEST(Rfpt, FirstCycleUsesTheDesiredAcceleration) {
  RfptDeformation<2> rfpt({});
  EXPECT_EQ(rfpt.Start(Vec2(1.5, -2)), Vec2(1.5, -2));
}

TEST(Rfpt, KeepsTheFixedPoint) {
  // q̈_{n−1} = r_d,n  ⇒  r_n = r_{n−1}.
  RfptDeformation<2> rfpt({});
  rfpt.Start(Vec2(0.3, 0.4));
  rfpt.Next(Vec2(7, -1), Vec2(0.5, 0.1));  // move r away from r_d first
  const Vec2 held = rfpt.command();
  const Vec2 r_desired(2.25, -4.5);
  EXPECT_EQ(rfpt.Next(r_desired, r_desired), held);
}

TEST(Rfpt, MatchesEq6ByHand) {
  const RfptParams p{-1e6, 1.0, 1e-8};
  RfptDeformation<2> rfpt(p);
  const Vec2 r_prev(1, 2), qdd(3, -1), rd(0.5, 0.5);
  rfpt.Start(r_prev);
  const Vec2 h = qdd - rd;
  const double B = p.Bc * (p.Ac * h.norm()) / (1 + p.Ac * h.norm());
  const Vec2 expected = (1 + B) * r_prev + B * p.Kc * h / h.norm();
  EXPECT_NEAR((rfpt.Next(qdd, rd) - expected).norm(), 0, 1e-12);
}

TEST(Rfpt, ConvergesToTheCommandThatRealisesTheDesiredAcceleration) {
  // A "plant" that responds to a command r with a wrong gain and an offset: q̈ =
  // G r + c.
  Eigen::Matrix2d gain;
  gain << 0.6, 0.1, -0.05, 1.4;
  const Vec2 offset(3, -2);
  const Vec2 r_desired(1.7, -0.8);
  RfptDeformation<2> rfpt({});
  Vec2 r = rfpt.Start(r_desired);
  for (int n = 0; n < 20000; ++n) r = rfpt.Next(gain * r + offset, r_desired);
  const Vec2 realised = gain * r + offset;
  EXPECT_LT((realised - r_desired).norm(), 1e-9);
  // The computed-torque answer r = r_d would have been far off.
  EXPECT_GT((gain * r_desired + offset - r_desired).norm(), 1.0);
}

}  // namespace
}  // namespace rfpt
