// Over ROS: when commands stop, the watchdog drops the speed reference after cmd_timeout and the vehicle
// comes to rest with its steering held.
#include <cmath>

#include <gtest/gtest.h>

#include "romeo/DcxState.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
constexpr double kCmdTimeout = 0.5, kCurvature = 0.15;

TEST(Watchdog, VehicleStopsWhenCommandsStop)
{
  ros::NodeHandle nh("romeo6");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth");
  Recorder<romeo::DcxState> dcx(nh, "dcx");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && cmd.getNumSubscribers() > 0; }, 20.0));

  bool sending = true;
  ros::WallTime last_sent;
  ros::WallTimer pub = nh.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) {
    if (!sending)
      return;
    romeo::DriveCommand c;
    c.speed = 2.0;
    c.curvature = kCurvature;
    cmd.publish(c);
    last_sent = ros::WallTime::now();
  });
  ASSERT_TRUE(waitFor([&] { return truth.last().twist.twist.linear.x > 1.5; }, 15.0));
  sending = false;
  const ros::WallTime stopped = ros::WallTime::now();
  const double speed_at_stop = truth.last().twist.twist.linear.x;

  // Still accelerating toward 2 m/s until the watchdog fires...
  ASSERT_TRUE(waitFor([&] { return ros::WallTime::now() - stopped > ros::WallDuration(kCmdTimeout * 0.6); }, 5.0));
  EXPECT_GT(truth.last().twist.twist.linear.x, speed_at_stop);
  // ...then it slows down within a few periods of cmd_timeout...
  double peak = 0.0;
  ASSERT_TRUE(waitFor(
      [&] {
        peak = std::max(peak, truth.last().twist.twist.linear.x);
        return truth.last().twist.twist.linear.x < peak - 0.02;
      },
      kCmdTimeout + 1.0));
  EXPECT_LT((ros::WallTime::now() - last_sent).toSec(), kCmdTimeout + 0.5);
  // ...and comes to rest (speed below 5 mm/s; T_v = 1 s => about 6 s).
  ASSERT_TRUE(waitFor([&] { return std::fabs(truth.last().twist.twist.linear.x) < 0.005; }, 12.0));
  EXPECT_LT(std::fabs(truth.last().twist.twist.linear.x), 0.005);
  // Steering held at the last commanded curvature.
  EXPECT_NEAR(dcx.last().steering_angle, std::atan(kCurvature * 1.65), 0.01);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_watchdog");
  return RUN_ALL_TESTS();
}
