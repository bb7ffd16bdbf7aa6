// Over ROS: NaN and Inf commands neither crash the manager nor move the vehicle, and do not keep a
// moving vehicle alive past the watchdog.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{

TEST(NanCommand, IsRejectedAndTheManagerLives)
{
  ros::NodeHandle nh("romeo8");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && cmd.getNumSubscribers() > 0; }, 20.0));
  const double x0 = truth.last().pose.pose.position.x, y0 = truth.last().pose.pose.position.y;

  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  romeo::DriveCommand c;
  int phase = 0, sent = 0;
  ros::WallTimer pub = nh.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) {
    ++sent;
    c.speed = phase == 1 ? 1.0 : ((sent % 2) ? nan : inf);
    c.curvature = phase == 1 ? 0.0 : ((sent % 3) ? 0.1 : nan);
    cmd.publish(c);
  });
  // Two seconds of garbage: the vehicle stays where it is and the simulator keeps publishing.
  truth.clear();
  ASSERT_TRUE(waitFor([&] { return sent >= 40; }, 10.0));
  ASSERT_FALSE(truth.empty());
  EXPECT_GE(truth.msgs().size(), 30u);
  for (const auto& m : truth.msgs())
  {
    EXPECT_EQ(m->pose.pose.position.x, x0);
    EXPECT_EQ(m->pose.pose.position.y, y0);
    EXPECT_EQ(m->twist.twist.linear.x, 0.0);
  }

  // Valid commands still work after the garbage.
  phase = 1;
  ASSERT_TRUE(waitFor([&] { return truth.last().twist.twist.linear.x > 0.5; }, 10.0));

  // Garbage again: it does not keep the vehicle going; the watchdog brings it to rest.
  phase = 2;
  ASSERT_TRUE(waitFor([&] { return truth.last().twist.twist.linear.x < 0.01; }, 12.0));
  EXPECT_TRUE(std::isfinite(truth.last().pose.pose.position.x));
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_nan_command");
  return RUN_ALL_TESTS();
}
