// Over ROS, in lockstep: an odometry configured for a gyro that never publishes waits gyro_wait (1 s of
// dcx stamps) for it, then integrates from curvature; simulated time keeps going meanwhile (a consumer
// holding the clock for gyro stamps that cannot come would stop the run) and the odometry follows the
// true track.
#include <cmath>

#include <gtest/gtest.h>
#include <tf2/utils.h>

#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{
TEST(OdometryWithoutGyro, TimeGoesOnAndTheTrackFollowsTheCurvature)
{
  ros::NodeHandle nh("romeo15");
  Recorder<nav_msgs::Odometry> truth(nh, "ground_truth"), odom(nh, "odom");
  ros::Publisher cmd = nh.advertise<romeo::DriveCommand>("cmd", 10);
  ASSERT_TRUE(waitFor([&] { return !truth.empty() && cmd.getNumSubscribers() > 0; }, 60.0));
  // A command stamped at its simulated time, republished every 0.1 s of simulated time.
  double last_sent = -1.0;
  ASSERT_TRUE(waitFor(
      [&] {
        const double now = truth.last().header.stamp.toSec();
        if (now - last_sent >= 0.1)
        {
          romeo::DriveCommand c;
          c.speed = 2.0;
          c.curvature = 0.1;
          cmd.publish(c);
          last_sent = now;
        }
        return now > 12.0;
      },
      60.0))
      << "simulated time stopped at " << truth.last().header.stamp.toSec() << " s";
  ASSERT_FALSE(odom.empty()) << "no odometry while the gyro is missing";
  const nav_msgs::Odometry& o = odom.last();
  // At most gyro_wait (1 s) and a few periods behind the truth.
  EXPECT_GT(o.header.stamp.toSec(), truth.last().header.stamp.toSec() - 1.3);
  // The track of a 10 m circle: the odometry (heading from curvature) is where the truth was at its stamp.
  const nav_msgs::Odometry* at = nullptr;
  for (const auto& m : truth.msgs())
    if (m->header.stamp == o.header.stamp)
      at = m.get();
  ASSERT_NE(at, nullptr);
  const double start_x = truth.msgs().front()->pose.pose.position.x, start_y = truth.msgs().front()->pose.pose.position.y;
  // odom frame = the start pose (REP-103 yaw 90 deg: x forward = map +y).
  const double fwd = at->pose.pose.position.y - start_y, left = -(at->pose.pose.position.x - start_x);
  EXPECT_GT(std::hypot(fwd, left), 5.0) << "the car drove";
  EXPECT_NEAR(o.pose.pose.position.x, fwd, 0.5);
  EXPECT_NEAR(o.pose.pose.position.y, left, 0.5);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_odometry_without_gyro");
  return RUN_ALL_TESTS();
}
