// The physics clock under a timer that falls behind: every grid step is taken once, on the grid.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/time/step_grid.h"

namespace
{

using Steps = std::vector<std::int64_t>;
constexpr std::int64_t kMs = 1000000;

TEST(StepGrid, OneStepPerTickOnTime)
{
  romeo::StepGrid g(10 * kMs, 100);
  EXPECT_EQ(g.due(1000 * kMs), Steps({ 1000 * kMs }));
  EXPECT_EQ(g.due(1010 * kMs), Steps({ 1010 * kMs }));
  EXPECT_EQ(g.due(1020 * kMs), Steps({ 1020 * kMs }));
}

TEST(StepGrid, TicksSkippedAndOffTheGridAreMadeUp)
{
  romeo::StepGrid g(10 * kMs, 100);
  g.due(0);
  g.due(10 * kMs);
  // A ROS timer 35 ms late skips the ticks it missed and resumes at "now", off the grid.
  EXPECT_EQ(g.due(45 * kMs), Steps({ 20 * kMs, 30 * kMs, 40 * kMs }));
  EXPECT_EQ(g.due(55 * kMs), Steps({ 50 * kMs }));
  EXPECT_EQ(g.due(59 * kMs), Steps({}));
  EXPECT_EQ(g.due(65 * kMs), Steps({ 60 * kMs }));
}

TEST(StepGrid, TimeBackOrAJumpStartsAgain)
{
  romeo::StepGrid g(10 * kMs, 100);
  g.due(5000 * kMs);
  EXPECT_EQ(g.due(100 * kMs), Steps({ 100 * kMs })) << "sim time restarted";
  EXPECT_EQ(g.due(110 * kMs), Steps({ 110 * kMs }));
  EXPECT_EQ(g.due(9000 * kMs), Steps({ 9000 * kMs })) << "beyond 100 steps: a new clock, not a catch-up";
}

}  // namespace
