// Method §9's divergence rule as DivergenceMonitor applies it.
#include "sim/divergence.h"

#include <gtest/gtest.h>

#include <limits>

namespace rfpt {
namespace {

TEST(Divergence, BoundedValuesPass) {
  DivergenceMonitor m;
  const AxisVector ok = AxisValues(1e10, -1e10);
  EXPECT_TRUE(m.CheckForce(0.1, ok));
  EXPECT_TRUE(m.CheckState(0.1, ok, ok, ok, false));
  EXPECT_FALSE(m.diverged());
}

TEST(Divergence, HugeOrNonFiniteForceStopsTheRunAtItsTime) {
  DivergenceMonitor m;
  EXPECT_FALSE(m.CheckForce(0.25, AxisValues(0.0, 1.0000001e10)));
  EXPECT_TRUE(m.diverged());
  EXPECT_EQ(m.at(), 0.25);
  EXPECT_STREQ(m.reason(), "non-finite or huge control force");
  DivergenceMonitor n;
  EXPECT_FALSE(n.CheckForce(
      0.5, AxisValues(std::numeric_limits<double>::quiet_NaN(), 0.0)));
}

TEST(Divergence, StateBeyondTheLimitOrFlaggedByTheEngine) {
  const AxisVector ok = AxisValues(0.0, 0.0);
  const AxisVector huge = AxisValues(0.0, -2e10);
  const AxisVector inf =
      AxisValues(std::numeric_limits<double>::infinity(), 0.0);
  for (const auto& [q, qd, qdd, flagged] :
       {std::tuple{huge, ok, ok, false}, std::tuple{ok, huge, ok, false},
        std::tuple{ok, ok, inf, false}, std::tuple{ok, ok, ok, true}}) {
    DivergenceMonitor m;
    EXPECT_FALSE(m.CheckState(1.5, q, qd, qdd, flagged));
    EXPECT_EQ(m.at(), 1.5);
    EXPECT_STREQ(m.reason(), "non-finite or huge state");
  }
}

TEST(Divergence, TheFirstVerdictSticks) {
  DivergenceMonitor m;
  const AxisVector ok = AxisValues(0.0, 0.0);
  EXPECT_FALSE(m.CheckState(1.0, ok, ok, ok, true));
  EXPECT_FALSE(m.CheckForce(2.0, AxisValues(1e300, 0.0)));
  EXPECT_FALSE(m.CheckForce(3.0, ok));
  EXPECT_EQ(m.at(), 1.0);
  EXPECT_STREQ(m.reason(), "non-finite or huge state");
  m.Reset();
  EXPECT_FALSE(m.diverged());
}

}  // namespace
}  // namespace rfpt
