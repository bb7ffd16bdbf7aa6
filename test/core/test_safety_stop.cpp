// The laser safety stop: a return on the arc ahead within v^2 / (2 a_b) + margin of the body's front stops
// the vehicle; one outside the corridor, beyond the distance or off the planned arc does not.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/guidance/safety_stop.h"

namespace romeo
{
namespace
{
SafetyStopConfig config()
{
  SafetyStopConfig c;
  c.braking_deceleration = 0.5;
  c.stop_margin = 1.0;
  c.half_width = 0.65;
  c.corridor_margin = 0.25;
  c.front = 2.2;
  c.laser_x = 2.0;
  return c;
}

/// A 181-beam half scan (1 degree, -90..90), empty but for the returns given as (beam, range).
ScanRanges scan(std::initializer_list<std::pair<int, float>> returns)
{
  ScanRanges s;
  s.angle_min = -M_PI / 2;
  s.angle_increment = M_PI / 180;
  s.range_min = 0.1;
  s.ranges.assign(181, std::numeric_limits<float>::infinity());
  for (const auto& r : returns)
    s.ranges[r.first] = r.second;
  return s;
}
}  // namespace

TEST(SafetyStop, StoppingDistanceIsQuadraticInSpeed)
{
  SafetyStop s(config());
  EXPECT_NEAR(s.stoppingDistance(0.0), 1.0, 1e-12);
  EXPECT_NEAR(s.stoppingDistance(2.0), 4.0 / 1.0 + 1.0, 1e-12);  // 2^2 / (2 * 0.5) + 1
  EXPECT_NEAR(s.stoppingDistance(1.0), 2.0, 1e-12);
}

TEST(SafetyStop, StopsForAReturnAheadWithinTheStoppingDistance)
{
  SafetyStop s(config());
  // Straight ahead at 5 m from the laser: 2 + 5 - 2.2 = 4.8 m in front of the body.
  EXPECT_NEAR(s.freeDistance(scan({ { 90, 5.0f } }), 0.0), 4.8, 1e-6);
  EXPECT_EQ(s.limit(scan({ { 90, 5.0f } }), 0.0, 2.0), 0.0);   // 4.8 <= 5.0
  EXPECT_EQ(s.limit(scan({ { 90, 5.0f } }), 0.0, 1.9), 1.9);   // 4.8 > 1.9^2 + 1 = 4.61
  EXPECT_EQ(s.limit(scan({}), 0.0, 2.0), 2.0);
}

TEST(SafetyStop, TheCorridorIsHalfWidthPlusMargin)
{
  SafetyStop s(config());
  // Beam 80 (-10 deg) at range r: lateral r sin(10 deg). 0.9 m wide on each side.
  const double in = 0.89 / std::sin(M_PI / 18), out = 0.91 / std::sin(M_PI / 18);
  EXPECT_LT(s.freeDistance(scan({ { 80, static_cast<float>(in) } }), 0.0), 10.0);
  EXPECT_EQ(s.freeDistance(scan({ { 80, static_cast<float>(out) } }), 0.0), std::numeric_limits<double>::infinity());
  // Beside the body (laser at 2.0 m, 0.5 m to the left): inside the corridor, no free distance.
  EXPECT_EQ(s.freeDistance(scan({ { 180, 0.5f } }), 0.0), 0.0);
}

TEST(SafetyStop, FollowsThePlannedArc)
{
  SafetyStop s(config());
  // A point on the left-turning arc of radius 5 (gamma 0.2), a quarter of the way round: (5, 5) in
  // base_link, from the laser at (2, 0): range sqrt(9 + 25), bearing atan2(5, 3).
  const double r = std::sqrt(34.0), b = std::atan2(5.0, 3.0);
  const int beam = static_cast<int>(std::lround((b + M_PI / 2) / (M_PI / 180)));
  const ScanRanges sc = scan({ { beam, static_cast<float>(r) } });
  // s = 5 pi / 2 = 7.85 m along the arc, 5.65 m ahead of the front (beam rounding: 1 degree).
  EXPECT_NEAR(s.freeDistance(sc, 0.2), 5.0 * M_PI / 2 - 2.2, 0.1);
  EXPECT_EQ(s.freeDistance(sc, 0.0), std::numeric_limits<double>::infinity());   // off a straight path
  EXPECT_EQ(s.freeDistance(sc, -0.2), std::numeric_limits<double>::infinity());  // off a right turn
  // Mirrored (right turn): the same.
  const int mirrored = 180 - beam;
  EXPECT_NEAR(s.freeDistance(scan({ { mirrored, static_cast<float>(r) } }), -0.2), 5.0 * M_PI / 2 - 2.2, 0.1);
  EXPECT_EQ(s.limit(sc, 0.2, 2.0), 2.0);  // 5.65 > 5
  EXPECT_EQ(s.limit(sc, 0.2, 2.2), 0.0);  // 5.65 <= 2.2^2 + 1 = 5.84
}

TEST(SafetyStop, ArcPositionOfPointsOnAndOffTheArc)
{
  const ArcPosition a = arcPosition(5.0, 5.0, 0.2);
  EXPECT_NEAR(a.s, 5.0 * M_PI / 2, 1e-12);
  EXPECT_NEAR(a.lateral, 0.0, 1e-12);
  const ArcPosition b = arcPosition(0.0, -10.0, -0.2);  // half-way round a right turn, radius 5
  EXPECT_NEAR(b.s, 5.0 * M_PI, 1e-12);
  EXPECT_NEAR(b.lateral, 0.0, 1e-12);
  const ArcPosition c = arcPosition(3.0, 1.0, 0.0);
  EXPECT_NEAR(c.s, 3.0, 1e-12);
  EXPECT_NEAR(c.lateral, 1.0, 1e-12);
}

TEST(SafetyStop, Rep117TooCloseIsAnObstacleAndNaNIsIgnored)
{
  SafetyStop s(config());
  EXPECT_EQ(s.freeDistance(scan({ { 90, -std::numeric_limits<float>::infinity() } }), 0.0), 0.0);
  EXPECT_EQ(s.freeDistance(scan({ { 90, std::numeric_limits<float>::quiet_NaN() } }), 0.0),
            std::numeric_limits<double>::infinity());
}

TEST(SafetyStop, BadConfigurationNamesTheParameter)
{
  SafetyStopConfig c = config();
  c.half_width = 0.0;
  try
  {
    SafetyStop s(c);
    FAIL() << "accepted half_width 0";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "half_width");
  }
  c = config();
  c.braking_deceleration = -1.0;
  EXPECT_THROW(SafetyStop{ c }, ConfigError);
}

}  // namespace romeo
