// The bounded, thinned track behind nav_msgs/Path: spacing, the moving tip, the bound, restarts.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/display/path_buffer.h"

namespace romeo
{
namespace
{

PathPose at(double t, double x, double y = 0.0)
{
  PathPose p;
  p.stamp = t;
  p.position = Eigen::Vector3d(x, y, 0.0);
  return p;
}

class PathBufferTest : public ::testing::Test
{
protected:
  PathBufferTest()
  {
    config_.max_poses = 5;
    config_.min_spacing = 1.0;
  }
  PathConfig config_;
};

TEST_F(PathBufferTest, StoredPosesAreAtLeastTheSpacingApartAndTheTipIsTheNewest)
{
  PathBuffer path(config_);
  // 0.1 m steps: poses are kept 1 m apart, and the newest pose is always the last one.
  for (int i = 0; i <= 35; ++i)
  {
    ASSERT_TRUE(path.add(at(0.1 * i, 0.1 * i)));
    EXPECT_DOUBLE_EQ(path.poses().back().position.x(), 0.1 * i);
  }
  const auto& p = path.poses();
  ASSERT_EQ(p.size(), 5u);  // 0, 1, 2, 3 and the tip at 3.5
  for (std::size_t i = 0; i + 2 < p.size(); ++i)
    EXPECT_GE((p[i + 1].position - p[i].position).norm(), 1.0 - 1e-9);
  EXPECT_NEAR(p[3].position.x(), 3.0, 1e-9);
  EXPECT_NEAR(p[4].position.x(), 3.5, 1e-9);
}

TEST_F(PathBufferTest, TheOldestPosesGoFirstAtTheBound)
{
  PathBuffer path(config_);
  for (int i = 0; i < 20; ++i)
    path.add(at(i, 2.0 * i));  // every pose is beyond the spacing
  ASSERT_EQ(path.poses().size(), 5u);
  EXPECT_DOUBLE_EQ(path.poses().front().position.x(), 30.0);
  EXPECT_DOUBLE_EQ(path.poses().back().position.x(), 38.0);
}

TEST_F(PathBufferTest, AStandingVehicleDoesNotGrowThePath)
{
  PathBuffer path(config_);
  for (int i = 0; i < 1000; ++i)
    path.add(at(0.01 * i, 0.0, 1e-4 * (i % 3)));  // jitter far below the spacing
  EXPECT_EQ(path.poses().size(), 2u);  // the first pose and the tip
}

TEST_F(PathBufferTest, ZeroSpacingKeepsEveryPose)
{
  config_.min_spacing = 0.0;
  PathBuffer path(config_);
  for (int i = 0; i < 4; ++i)
    path.add(at(i, 0.0));
  EXPECT_EQ(path.poses().size(), 4u);
}

TEST_F(PathBufferTest, NonFinitePosesAreRefused)
{
  PathBuffer path(config_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(path.add(at(nan, 0.0)));
  EXPECT_FALSE(path.add(at(0.0, nan)));
  PathPose p = at(0.0, 0.0);
  p.orientation.w() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(path.add(p));
  EXPECT_TRUE(path.poses().empty());
  EXPECT_TRUE(path.add(at(1.0, 1.0)));
  EXPECT_FALSE(path.add(at(2.0, nan)));
  EXPECT_EQ(path.poses().size(), 1u);
}

TEST_F(PathBufferTest, TimeGoingBackStartsANewTrack)
{
  PathBuffer path(config_);
  path.add(at(10.0, 0.0));
  path.add(at(11.0, 5.0));
  ASSERT_EQ(path.poses().size(), 2u);
  EXPECT_TRUE(path.add(at(1.0, 100.0)));  // a restarted simulation, a looped bag
  ASSERT_EQ(path.poses().size(), 1u);
  EXPECT_DOUBLE_EQ(path.poses().front().position.x(), 100.0);
}

TEST(PathConfig, RejectsNonsenseByName)
{
  EXPECT_NO_THROW(PathConfig().validate());
  auto rejected = [](PathConfig c) -> std::string {
    try
    {
      c.validate();
    }
    catch (const ConfigError& e)
    {
      return e.param();
    }
    return "";
  };
  PathConfig c;
  c.max_poses = 1;
  EXPECT_EQ(rejected(c), "max_poses");
  c = PathConfig();
  c.min_spacing = -0.1;
  EXPECT_EQ(rejected(c), "min_spacing");
  c = PathConfig();
  c.min_spacing = std::nan("");
  EXPECT_EQ(rejected(c), "min_spacing");
  c = PathConfig();
  c.publish_rate = 0.0;
  EXPECT_EQ(rejected(c), "publish_rate");
}

}  // namespace
}  // namespace romeo
