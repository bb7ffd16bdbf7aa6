// Pure pursuit: the lookahead, the curvature 2 sin(alpha) / l and its limit, the speed from the path's
// curvature and the path's end, and a progress that never goes back. Values worked by hand in comments.
#include <cmath>

#include <gtest/gtest.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/guidance/path_follower_config.h"
#include "romeo/core/guidance/pure_pursuit.h"

namespace romeo
{
namespace
{
PurePursuitConfig config()
{
  PurePursuitConfig c;
  c.lookahead_min = 2.0;
  c.lookahead_gain = 1.0;
  c.lookahead_max = 6.0;
  c.max_curvature = 0.35;
  c.max_speed = 3.0;
  c.max_lateral_acceleration = 1.0;
  c.braking_deceleration = 0.5;
  c.goal_tolerance = 0.2;
  c.speed_lag = 0.5;
  return c;
}
const Polyline kStraight({ { 0, 0 }, { 100, 0 } });
}  // namespace

TEST(PurePursuit, OnAStraightPathGoesStraightAtFullSpeed)
{
  PurePursuit f(config());
  f.setPath(kStraight);
  const PursuitCommand c = f.command({ 10.0, 0.0, 0.0 }, 1.0);
  EXPECT_EQ(c.curvature, 0.0);
  EXPECT_EQ(c.speed, 3.0);
  EXPECT_NEAR(c.progress, 10.0, 1e-12);
  EXPECT_NEAR(c.lookahead, 3.0, 1e-12);  // 2 + 1 s * 1 m/s
  EXPECT_NEAR(c.goal.x(), 13.0, 1e-12);
}

TEST(PurePursuit, CurvatureIsTwoSinAlphaOverTheGoalsDistance)
{
  PurePursuit f(config());
  f.setPath(kStraight);
  // 0.5 m left of the path, heading along it, at rest: goal 2 m ahead on the path, at (2, -0.5) in the
  // vehicle's frame: l^2 = 4.25, sin(alpha) = -0.5 / l, gamma = 2 (-0.5) / 4.25 = -0.235294 (right).
  const PursuitCommand c = f.command({ 10.0, 0.5, 0.0 }, 0.0);
  EXPECT_NEAR(c.curvature, -1.0 / 4.25, 1e-12);
  // The same geometry turned by 90 degrees (path along +y, vehicle 0.5 m to its right, i.e. at x = +0.5):
  PurePursuit g(config());
  g.setPath(Polyline({ { 0, 0 }, { 0, 100 } }));
  EXPECT_NEAR(g.command({ 0.5, 10.0, M_PI / 2 }, 0.0).curvature, 1.0 / 4.25, 1e-12);
}

TEST(PurePursuit, LookaheadGrowsWithSpeedUpToItsLimit)
{
  PurePursuit f(config());
  f.setPath(kStraight);
  EXPECT_NEAR(f.command({ 0, 0, 0 }, 0.0).lookahead, 2.0, 1e-12);
  EXPECT_NEAR(f.command({ 0, 0, 0 }, 2.5).lookahead, 4.5, 1e-12);
  EXPECT_NEAR(f.command({ 0, 0, 0 }, -2.5).lookahead, 4.5, 1e-12);
  EXPECT_NEAR(f.command({ 0, 0, 0 }, 10.0).lookahead, 6.0, 1e-12);
  // A longer lookahead steers less: 0.5 m off at 2.5 m/s, goal (4.5, -0.5): -1 / 20.5.
  EXPECT_NEAR(f.command({ 0, 0.5, 0 }, 2.5).curvature, -1.0 / 20.5, 1e-12);
}

TEST(PurePursuit, CurvatureIsLimitedAndSpeedFollowsIt)
{
  PurePursuit f(config());
  f.setPath(kStraight);
  // 3 m off: goal (2, -3), gamma = -6 / 13 = -0.46 -> -0.35; a_lat 1: v = sqrt(1 / 0.35) = 1.690.
  const PursuitCommand c = f.command({ 10.0, 3.0, 0.0 }, 0.0);
  EXPECT_EQ(c.curvature, -0.35);
  EXPECT_NEAR(c.speed, std::sqrt(1.0 / 0.35), 1e-12);
}

TEST(PurePursuit, SpeedFromTheCurvatureAheadUnderTheLateralAccelerationLimit)
{
  // A straight 20 m, then a quarter circle of radius 4 (kappa 0.25): v there sqrt(1 / 0.25) = 2 m/s;
  // before it, sqrt(4 + 2 * 0.5 * d) at d m before the curve's first vertex (s = 20).
  std::vector<Eigen::Vector2d> p{ { 0, 0 } };
  for (int i = 0; i <= 45; ++i)
  {
    const double a = M_PI / 2 * i / 45;
    p.emplace_back(20.0 + 4.0 * std::sin(a), 4.0 - 4.0 * std::cos(a));
  }
  p.emplace_back(24.0, 40.0);
  const Polyline path(p);
  PurePursuit f(config());
  f.setPath(path);
  const double k1 = path.curvatureAt(2);  // the first vertex inside the arc
  EXPECT_NEAR(k1, 0.25, 1e-3);
  // The strictest vertex ahead decides: at s = 18.5, 1.5 m + the arc before it.
  double expect = 3.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    if (path.curvatureAt(i) != 0.0 && path.sAt(i) >= 18.5)
      expect = std::min(expect, std::sqrt(1.0 / std::fabs(path.curvatureAt(i)) + (path.sAt(i) - 18.5)));
  EXPECT_NEAR(f.speedLimit(18.5, 0.0), expect, 1e-12);
  // The first vertex inside the arc is one 2-degree chord (0.14 m) past s = 20: sqrt(4 + 1.64) = 2.375.
  EXPECT_NEAR(f.speedLimit(18.5, 0.0), std::sqrt(4.0 + 1.5 + 0.1396), 0.001);
  EXPECT_NEAR(f.speedLimit(path.sAt(20), 0.0), 2.0, 0.01);            // on the arc
  EXPECT_NEAR(f.speedLimit(0.0, 0.0), 3.0, 1e-12);                    // far before it: max_speed
}

TEST(PurePursuit, DeceleratesToZeroAtTheEnd)
{
  PurePursuit f(config());
  f.setPath(Polyline({ { 0, 0 }, { 10, 0 } }));
  // 10 - 0.2 - 8 = 1.8 m left, less the 0.5 s lag at 1 m/s: sqrt(2 * 0.5 * 1.3) = 1.140 m/s; at 2 m/s
  // sqrt(0.8).
  EXPECT_NEAR(f.command({ 8.0, 0.0, 0.0 }, 1.0).speed, std::sqrt(1.3), 1e-12);
  EXPECT_NEAR(f.command({ 8.0, 0.0, 0.0 }, -2.0).speed, std::sqrt(0.8), 1e-12);
  const PursuitCommand end = f.command({ 9.85, 0.0, 0.0 }, 0.3);
  EXPECT_TRUE(end.done);
  EXPECT_EQ(end.speed, 0.0);
}

TEST(PurePursuit, ProgressNeverGoesBack)
{
  PurePursuit f(config());
  f.setPath(Polyline({ { 0, 0 }, { 10, 0 }, { 10, 2 }, { 0, 2 } }));
  EXPECT_NEAR(f.command({ 6.0, 0.0, 0.0 }, 0.0).progress, 6.0, 1e-12);
  // Pushed back 3 m: progress stays at 6 (the goal does not come back towards the vehicle).
  EXPECT_NEAR(f.command({ 3.0, 0.0, 0.0 }, 0.0).progress, 6.0, 1e-12);
  // Round the corner (s = 11), then at (6, 1.7): 0.3 m from the way back (s = 16), and the way out
  // (1.7 m) is behind the progress.
  f.command({ 9.5, 1.0, M_PI / 2 }, 0.0);
  EXPECT_NEAR(f.command({ 6.0, 1.7, M_PI }, 0.0).progress, 16.0, 1e-12);
  f.reset();
  EXPECT_NEAR(f.command({ 3.0, 0.0, 0.0 }, 0.0).progress, 3.0, 1e-12);
}

TEST(PurePursuit, BadConfigurationNamesTheParameter)
{
  auto bad = [](auto change) {
    PurePursuitConfig c = config();
    change(c);
    try
    {
      c.validate();
    }
    catch (const ConfigError& e)
    {
      return e.param();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.lookahead_min = 0.0; }), "lookahead_min");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.lookahead_max = 1.0; }), "lookahead_max");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_lateral_acceleration = -1.0; }), "max_lateral_acceleration");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.braking_deceleration = NAN; }), "braking_deceleration");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_speed = 0.0; }), "max_speed");
  EXPECT_EQ(bad([](PurePursuitConfig&) {}), "accepted");
  EXPECT_THROW(PurePursuit(PurePursuitConfig{ 2.0, 1.0, 1.0 }), ConfigError);
}

TEST(PathFollowerConfig, EveryPartIsValidatedUnderTheNodesParameterNames)
{
  auto bad = [](auto change) {
    PathFollowerConfig c;
    change(c);
    try
    {
      c.validate();
    }
    catch (const ConfigError& e)
    {
      return e.param();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(bad([](PathFollowerConfig&) {}), "accepted");
  EXPECT_EQ(bad([](PathFollowerConfig& c) { c.period = 0.0; }), "period");
  EXPECT_EQ(bad([](PathFollowerConfig& c) { c.lag = -0.05; }), "lag");
  EXPECT_EQ(bad([](PathFollowerConfig& c) { c.tf_timeout = 0.0; }), "tf_timeout");
  EXPECT_EQ(bad([](PathFollowerConfig& c) { c.map_frame = ""; }), "map_frame");
  EXPECT_EQ(bad([](PathFollowerConfig& c) { c.pursuit.lookahead_gain = -1.0; }), "lookahead_gain");
  EXPECT_EQ(bad([](PathFollowerConfig& c) { c.safety.corridor_margin = -0.1; }), "corridor_margin");
}

}  // namespace romeo
