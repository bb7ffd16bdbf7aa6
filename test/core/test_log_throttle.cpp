// LogThrottle, behind every throttled log line (error_repeat, the drivers' and command inputs' logs):
// the first call passes, then at most one per period measured from the last line that passed, and a
// clock that goes back starts again. Deterministic: the times are arguments.
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/common/log_throttle.h"

namespace romeo
{
namespace
{

// The times at which ready() passed, calling it every `step` s from 0 to `until` s.
std::vector<double> passed(LogThrottle& t, double step, double until)
{
  std::vector<double> out;
  for (int k = 0; k * step <= until + 1e-9; ++k)
    if (t.ready(k * step))
      out.push_back(k * step);
  return out;
}

TEST(LogThrottle, FirstAlwaysThenOncePerPeriodFromTheLastLine)
{
  // error_repeat's default, 30 s, against a failure repeating every second for 100 s: lines at 0, 30,
  // 60, 90. A throttle that restarts its period at every call (a debounce) would log only at 0; one
  // that does not throttle, 101 lines.
  LogThrottle t(30.0);
  EXPECT_EQ(passed(t, 1.0, 100.0), (std::vector<double>{ 0.0, 30.0, 60.0, 90.0 }));

  // The period is measured from the line that passed, not from a fixed grid: after a pause the next
  // call passes at once, and the period counts from it.
  LogThrottle u(30.0);
  EXPECT_TRUE(u.ready(5.0));
  EXPECT_FALSE(u.ready(34.999));
  EXPECT_TRUE(u.ready(35.0));  // exactly one period later
  EXPECT_FALSE(u.ready(35.0));  // the same instant again
  EXPECT_TRUE(u.ready(200.0));
  EXPECT_FALSE(u.ready(229.0));
  EXPECT_TRUE(u.ready(230.5));
}

TEST(LogThrottle, PeriodIsTheConfiguredOne)
{
  // Same calls, two periods: 0.5 s passes twice a second, 10 s once in ten.
  LogThrottle fast(0.5), slow(10.0);
  EXPECT_EQ(passed(fast, 0.25, 2.0).size(), 5u);  // 0, 0.5, 1.0, 1.5, 2.0
  EXPECT_EQ(passed(slow, 0.25, 25.0), (std::vector<double>{ 0.0, 10.0, 20.0 }));
}

TEST(LogThrottle, ClockGoingBackStartsAgainAndInstancesAreIndependent)
{
  LogThrottle t(30.0);
  EXPECT_TRUE(t.ready(1000.0));
  EXPECT_FALSE(t.ready(1010.0));
  // Sim time restarted: not silenced for the 970 s until the old stamp comes round again.
  EXPECT_TRUE(t.ready(5.0));
  EXPECT_FALSE(t.ready(6.0));
  EXPECT_TRUE(t.ready(35.0));
  // Two throttles (two drivers, or two kinds of fault) do not share a state.
  LogThrottle a(30.0), b(30.0);
  EXPECT_TRUE(a.ready(0.0));
  EXPECT_TRUE(b.ready(1.0));
  EXPECT_FALSE(a.ready(2.0));
  EXPECT_FALSE(b.ready(2.0));
}

}  // namespace
}  // namespace romeo
