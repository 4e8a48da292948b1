// The RFPT deformation of eq. 6.
#include "control/rfpt.h"

#include <gtest/gtest.h>

namespace rfpt {
namespace {

using Vec2 = Eigen::Vector2d;

TEST(RfptSigmoid, IsXOverOnePlusAbsX) {
  EXPECT_DOUBLE_EQ(RfptSigmoid(0), 0);
  EXPECT_DOUBLE_EQ(RfptSigmoid(1), 0.5);
  EXPECT_DOUBLE_EQ(RfptSigmoid(-3), -0.75);
}

TEST(Rfpt, KeepsTheFixedPoint) {
  // q̈_{n−1} = r_d,n  ⇒  r_n = r_{n−1}.
  const Vec2 held(0.3, 0.4);
  const Vec2 r_desired(2.25, -4.5);
  EXPECT_EQ(RfptNext<2>({}, held, r_desired, r_desired), held);
}

TEST(Rfpt, MovesAgainstTheResponseErrorWithTheSigmoidGain) {
  // Small ‖h‖: B ≈ Bc Ac ‖h‖, so r_n − (1 + B) r_{n−1} ≈ Bc Ac Kc h; with
  // Kc < 0 the command moves against h = q̈_{n−1} − r_d. Checked through the
  // sigmoid's limits rather than by retyping eq. 6.
  const RfptParams p{-1e6, 1.0, 1e-8};
  const Vec2 r_prev(1, 2), rd(0.5, 0.5);
  const Vec2 h_small(1e-3, -2e-3);
  const Vec2 r_small = RfptNext<2>(p, r_prev, Vec2(rd + h_small), rd);
  const Vec2 step = r_small - r_prev;
  const Vec2 linear = p.Bc * p.Ac * p.Kc * h_small;  // ≈ −0.01 h
  EXPECT_NEAR((step - linear).norm(), 0, 1e-5 * linear.norm());
  // Huge ‖h‖: B → Bc, r_n → (1 + Bc) r_{n−1} + Bc Kc ĥ.
  const Vec2 h_big(3e12, -4e12);
  const Vec2 r_big = RfptNext<2>(p, r_prev, Vec2(rd + h_big), rd);
  const Vec2 limit = 2 * r_prev + p.Kc * h_big.normalized();
  EXPECT_NEAR((r_big - limit).norm(), 0, 1e-3 * limit.norm());
}

TEST(Rfpt, ConvergesToTheCommandThatRealisesTheDesiredAcceleration) {
  // A "plant" that responds to a command r with a wrong gain and an offset: q̈ =
  // G r + c.
  Eigen::Matrix2d gain;
  gain << 0.6, 0.1, -0.05, 1.4;
  const Vec2 offset(3, -2);
  const Vec2 r_desired(1.7, -0.8);
  Vec2 r = r_desired;  // r_0 = r_d,0
  for (int n = 0; n < 20000; ++n) {
    r = RfptNext<2>({}, r, Vec2(gain * r + offset), r_desired);
  }
  const Vec2 realised = gain * r + offset;
  EXPECT_LT((realised - r_desired).norm(), 1e-9);
  // The computed-torque answer r = r_d would have been far off.
  EXPECT_GT((gain * r_desired + offset - r_desired).norm(), 1.0);
}

}  // namespace
}  // namespace rfpt
