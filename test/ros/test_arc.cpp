// Over ROS: a constant command drives the true pose onto the analytic circle of radius 1/gamma, starting
// from the pose given on the command line (robot 5 at x=2, y=-3, 30 degrees from +Y).
#include <cmath>

#include <gtest/gtest.h>

#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;
using romeo_test::yawOf;

namespace
{
constexpr double kSpeed = 2.0, kCurvature = 0.2, kTv = 1.0, kTg = 0.4;

TEST(Arc, ConstantCommandTracesTheAnalyticCircle)
{
  ros::NodeHandle nh("romeo5");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && cmd.getNumSubscribers() > 0; }, 20.0));

  // The start pose from the launch arguments: seed theta 30 deg => REP-103 yaw 120 deg.
  const nav_msgs::Odometry start = truth.last();
  EXPECT_NEAR(start.pose.pose.position.x, 2.0, 1e-9);
  EXPECT_NEAR(start.pose.pose.position.y, -3.0, 1e-9);
  EXPECT_NEAR(yawOf(start), 120.0 * M_PI / 180.0, 1e-9);
  EXPECT_EQ(start.header.frame_id, "map");
  EXPECT_EQ(start.child_frame_id, "romeo5/base_link");

  ros::WallTimer pub = nh.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) {
    romeo::DriveCommand c;
    c.header.stamp = ros::Time::now();
    c.speed = kSpeed;
    c.curvature = kCurvature;
    cmd.publish(c);
  });
  // Wait until the lags have settled (speed within 1 mm/s), then observe two more seconds.
  ASSERT_TRUE(waitFor([&] { return std::fabs(truth.last().twist.twist.linear.x - kSpeed) < 1e-3; }, 20.0));
  truth.clear();
  ASSERT_TRUE(waitFor([&] { return truth.msgs().size() >= 200; }, 10.0));

  const double r = 1.0 / kCurvature;
  // The centre of the circle the vehicle is on now: one radius to the left of its heading.
  const nav_msgs::Odometry& first = *truth.msgs().front();
  const double yaw0 = yawOf(first);
  const double cx = first.pose.pose.position.x - r * std::sin(yaw0);
  const double cy = first.pose.pose.position.y + r * std::cos(yaw0);
  for (const auto& m : truth.msgs())
  {
    const double d = std::hypot(m->pose.pose.position.x - cx, m->pose.pose.position.y - cy);
    EXPECT_NEAR(d, r, 0.01);
    EXPECT_NEAR(m->twist.twist.angular.z, kSpeed * kCurvature, 1e-3);
  }
  // The ideal circle, had (v, gamma) applied from the start pose: its centre is one radius to the left of
  // the start. The lags delay the turn by about (T_v + T_gamma) of travel, which bounds the offset.
  const double ideal_cx = start.pose.pose.position.x - r * std::sin(yawOf(start));
  const double ideal_cy = start.pose.pose.position.y + r * std::cos(yawOf(start));
  const double offset = std::hypot(cx - ideal_cx, cy - ideal_cy);
  EXPECT_LT(offset, kSpeed * (kTv + kTg));
  EXPECT_GT(offset, 0.1);  // and the lags are really there
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_arc");
  return RUN_ALL_TESTS();
}
