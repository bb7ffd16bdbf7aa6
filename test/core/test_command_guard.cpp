// Safety logic at the last link: non-finite rejection, clamping, the watchdog.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/core/command_guard.h"

namespace romeo
{
namespace
{

class CommandGuardTest : public ::testing::Test
{
protected:
  VehicleConfig vehicle_;
  CommandGuard guard_{ vehicle_, 0.5 };
};

TEST_F(CommandGuardTest, NoCommandMeansStandStill)
{
  EXPECT_TRUE(guard_.timedOut(0.0));
  EXPECT_EQ(guard_.reference(10.0).speed, 0.0);
  EXPECT_EQ(guard_.reference(10.0).curvature, 0.0);
}

TEST_F(CommandGuardTest, ValidCommandIsAppliedUntilTheTimeout)
{
  EXPECT_EQ(guard_.submit(1.0, 2.0, 0.1).verdict, CommandVerdict::Accepted);
  EXPECT_FALSE(guard_.timedOut(1.5));
  EXPECT_DOUBLE_EQ(guard_.reference(1.5).speed, 2.0);
  EXPECT_DOUBLE_EQ(guard_.reference(1.5).curvature, 0.1);
  EXPECT_TRUE(guard_.timedOut(1.5001));
  // Watchdog: speed to zero, steering held.
  EXPECT_EQ(guard_.reference(1.6).speed, 0.0);
  EXPECT_DOUBLE_EQ(guard_.reference(1.6).curvature, 0.1);
  // A fresh command revives it.
  guard_.submit(2.0, 1.0, -0.2);
  EXPECT_DOUBLE_EQ(guard_.reference(2.1).speed, 1.0);
}

TEST_F(CommandGuardTest, NonFiniteCommandsAreRejectedAndDoNotFeedTheWatchdog)
{
  guard_.submit(0.0, 1.0, 0.05);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(guard_.submit(0.3, nan, 0.0).verdict, CommandVerdict::RejectedNonFinite);
  EXPECT_EQ(guard_.submit(0.4, 1.0, inf).verdict, CommandVerdict::RejectedNonFinite);
  EXPECT_EQ(guard_.submit(0.45, -inf, nan).verdict, CommandVerdict::RejectedNonFinite);
  EXPECT_DOUBLE_EQ(guard_.reference(0.45).speed, 1.0);  // previous command stands
  EXPECT_DOUBLE_EQ(guard_.reference(0.45).curvature, 0.05);
  EXPECT_TRUE(guard_.timedOut(0.6));  // NaNs did not keep it alive
  EXPECT_EQ(guard_.reference(0.6).speed, 0.0);
}

TEST_F(CommandGuardTest, NanBeforeAnyCommandLeavesTheVehicleStill)
{
  EXPECT_EQ(guard_.submit(0.0, std::nan(""), std::nan("")).verdict, CommandVerdict::RejectedNonFinite);
  EXPECT_EQ(guard_.reference(0.0).speed, 0.0);
  EXPECT_EQ(guard_.reference(0.0).curvature, 0.0);
}

TEST_F(CommandGuardTest, ZeroTimeoutKeepsTheLastReferenceAsTheSeedDoes)
{
  CommandGuard seed_like(vehicle_, 0.0);
  EXPECT_TRUE(seed_like.timedOut(0.0));  // nothing received yet: standing still
  EXPECT_EQ(seed_like.reference(0.0).speed, 0.0);
  seed_like.submit(1.0, 2.0, 0.1);
  for (const double t : { 1.0, 1.5001, 60.0, 1e6 })
  {
    EXPECT_FALSE(seed_like.timedOut(t)) << t;
    EXPECT_DOUBLE_EQ(seed_like.reference(t).speed, 2.0) << t;
    EXPECT_DOUBLE_EQ(seed_like.reference(t).curvature, 0.1) << t;
  }
  // Garbage is still rejected, and the last valid reference stands.
  EXPECT_EQ(seed_like.submit(2.0, std::nan(""), 0.0).verdict, CommandVerdict::RejectedNonFinite);
  EXPECT_DOUBLE_EQ(seed_like.reference(100.0).speed, 2.0);
  // The default guard with the same history has stopped long ago.
  guard_.submit(1.0, 2.0, 0.1);
  EXPECT_EQ(guard_.reference(60.0).speed, 0.0);
}

TEST_F(CommandGuardTest, OutOfRangeCommandsAreClamped)
{
  const CommandResult r = guard_.submit(0.0, 8.0, -1.0);
  EXPECT_EQ(r.verdict, CommandVerdict::Clamped);
  EXPECT_TRUE(r.clamped.speed_clamped);
  EXPECT_TRUE(r.clamped.curvature_clamped);
  EXPECT_DOUBLE_EQ(guard_.reference(0.1).speed, vehicle_.max_speed);
  EXPECT_DOUBLE_EQ(guard_.reference(0.1).curvature, -vehicle_.maxCurvature());
  guard_.submit(0.2, -5.0, 0.0);
  EXPECT_DOUBLE_EQ(guard_.reference(0.3).speed, vehicle_.min_speed);
}

}  // namespace
}  // namespace romeo
